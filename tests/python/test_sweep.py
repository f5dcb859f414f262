"""sfgm.evaluate / sfgm.train and `python3 -m sfgm.sweep` write what the CLI writes, byte for byte."""
import os
import shutil
import subprocess
import sys

import pytest

import sfgm
from conftest import ROOT, run_cli, scenario

POLICY = os.path.join(ROOT, "assets", "ql-sfgm.policy")
EVALUATE = [scenario("test_narrow.json"), scenario("test_indoor.json"), "--policy", POLICY, "--trials", "2",
            "--seed", "5"]


def files_of(folder):
    return {name: open(os.path.join(folder, name), "rb").read() for name in sorted(os.listdir(folder))}


def cli_evaluate(sfgm_bin, out):
    """`sfgm evaluate` into `out`, moved aside so the other run can use the same --out."""
    run_cli(sfgm_bin, "evaluate", *EVALUATE, "--out", str(out))
    written = files_of(out)
    shutil.rmtree(out)
    return written


def sweep(*args):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([os.path.dirname(os.path.dirname(sfgm.__file__))] +
                                                      sys.path))
    return subprocess.run([sys.executable, "-m", "sfgm.sweep", *args], capture_output=True, text=True, env=env,
                          timeout=240)


def test_evaluate_call_writes_the_cli_s_files(sfgm_bin, tmp_path):
    out = tmp_path / "report"
    expected = cli_evaluate(sfgm_bin, out)
    result = sfgm.evaluate(*EVALUATE[:2], out=out, policy=POLICY, trials=2, seed=5)
    assert files_of(out) == expected
    assert len(result.trials) == 2 * 2 * 4 and result.trials[0]["method"] == "ql-sfgm"
    assert str(out / "trials.csv") in result.files


def test_sweep_on_two_local_workers_writes_the_cli_s_files(sfgm_bin, tmp_path):
    out = tmp_path / "report"
    expected = cli_evaluate(sfgm_bin, out)
    done = sweep("evaluate", *EVALUATE, "--out", str(out), "--workers", "2", "--batch", "3")
    assert done.returncode == 0, done.stderr
    assert files_of(out) == expected  # trials.csv, report.md, families.md, the figures
    assert "6/6 batches done" in done.stderr
    assert not os.path.exists(str(out) + ".sweep")


def test_a_sweep_resumes_from_its_kept_tasks(sfgm_bin, tmp_path):
    out = tmp_path / "report"
    expected = cli_evaluate(sfgm_bin, out)
    from sfgm import sweep as module
    # A first run that loses its tasks after the first three: the finished ones are kept.
    real = module.evaluate_task
    calls = []

    def flaky(args, inputs, begin, end):
        calls.append(begin)
        if begin >= 9:
            raise RuntimeError("worker lost")
        return real(args, inputs, begin, end)

    from distributed import Client
    own = module.split_arguments(["evaluate", "--batch", "3"])[2]
    with Client(processes=False, n_workers=1, threads_per_worker=1, dashboard_address=None) as client:
        module.evaluate_task = flaky
        try:
            with pytest.raises(RuntimeError, match="worker lost"):
                module.sweep_evaluate(client, [*EVALUATE, "--out", str(out)], own, 1)
        finally:
            module.evaluate_task = real
    kept = [f for f in os.listdir(str(out) + ".sweep") if f.endswith(".task")]
    assert 1 <= len(kept) <= 3 and not os.path.exists(out)
    done = sweep("evaluate", *EVALUATE, "--out", str(out), "--workers", "1", "--batch", "3")
    assert done.returncode == 0, done.stderr
    assert "(%d kept from an earlier run)" % len(kept) in done.stderr
    assert files_of(out) == expected


def test_train_sweep_writes_each_seed_s_files(sfgm_bin, tmp_path):
    args = [scenario("train_narrow.json"), "--episodes", "3", "--no-tune-baseline"]
    for s in (1, 2):
        run_cli(sfgm_bin, "train", *args, "--seed", str(s), "--out", str(tmp_path / ("cli.seed%d.policy" % s)))
    done = sweep("train", *args, "--seeds", "1-2", "--out", str(tmp_path / "p.policy"), "--workers", "2")
    assert done.returncode == 0, done.stderr
    for s in (1, 2):
        for suffix in ("", ".curve.csv", ".curve.svg"):
            a = open(tmp_path / ("cli.seed%d.policy%s" % (s, suffix)), "rb").read()
            b = open(tmp_path / ("p.seed%d.policy%s" % (s, suffix)), "rb").read()
            assert a == b, (s, suffix)
    # sfgm.train: one seed, the same files.
    result = sfgm.train(*args[:1], out=tmp_path / "one.policy", episodes=3, tune_baseline=False, seed=1)
    assert open(tmp_path / "one.policy", "rb").read() == open(tmp_path / "cli.seed1.policy", "rb").read()
    assert len(result.trials) == 3


def test_a_bad_scenario_in_a_command_raises(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{\"format\": \"sfgm-scenario\", \"version\": 1, \"name\": 3}")
    with pytest.raises(sfgm.FileError, match="bad.json"):
        sfgm.evaluate(bad, out=tmp_path / "r", policy=POLICY, trials=1)
    with pytest.raises(ValueError, match="--trials"):
        sfgm.evaluate(scenario("test_narrow.json"), out=tmp_path / "r", policy=POLICY, trials=0)
