"""sfgm.evaluate and sfgm.train: the `sfgm evaluate` / `sfgm train` commands run in this
process, with the CLI's options as keyword arguments (docs/PYTHON.md)."""
import csv
import os
from dataclasses import dataclass, field

from . import _sfgm


@dataclass
class Result:
    """What a command wrote: `trials` (evaluate: trials.csv's rows; train: the learning curve's
    rows), each a dict of column -> str, and `files`, the paths written."""
    trials: list = field(default_factory=list)
    files: list = field(default_factory=list)


def options_to_args(options):
    """Keyword arguments as CLI options: tune_on=[a, b] -> --tune-on a b, by_family=True ->
    --by-family, baselines=False -> --no-baselines, trials=5 -> --trials 5."""
    args = []
    for key, value in options.items():
        flag = "--" + key.replace("_", "-")
        if value is None:
            continue
        if value is True:
            args.append(flag)
        elif value is False:
            args.append("--no-" + key.replace("_", "-"))
        elif isinstance(value, (list, tuple)):
            args.append(flag)
            args.extend(os.fspath(v) if isinstance(v, os.PathLike) else str(v) for v in value)
        else:
            args += [flag, os.fspath(value) if isinstance(value, os.PathLike) else str(value)]
    return args


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def evaluate(*scenarios, out, **options):
    """`sfgm evaluate SCENARIO... --out OUT [options]`, e.g.
    sfgm.evaluate("scenarios/test_narrow.json", policy="assets/ql-sfgm.policy", trials=5, out="/tmp/r").
    Returns Result(trials=trials.csv's rows, files=the files in OUT)."""
    _sfgm._run_cli(["evaluate", *map(os.fspath, scenarios), "--out", os.fspath(out), *options_to_args(options)])
    out = os.fspath(out)
    files = sorted(os.path.join(out, f) for f in os.listdir(out))
    return Result(read_csv(os.path.join(out, "trials.csv")), files)


def train(*scenarios, out, **options):
    """`sfgm train SCENARIO... --out POLICY [options]` (one seed; see python3 -m sfgm.sweep train
    for several). Returns Result(trials=the learning curve's rows, files=the policy and its curves)."""
    if "seeds" in options:
        raise ValueError("sfgm.train trains one seed; use `python3 -m sfgm.sweep train --seeds` for several")
    out = os.fspath(out)
    _sfgm._run_cli(["train", *map(os.fspath, scenarios), "--out", out, *options_to_args(options)])
    files = [p for p in (out, out + ".curve.csv", out + ".curve.svg", out + ".validation.csv") if os.path.exists(p)]
    return Result(read_csv(out + ".curve.csv"), files)
