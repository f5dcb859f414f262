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


@pytest.fixture(scope="module")
def expected(sfgm_bin, tmp_path_factory):
    """`sfgm evaluate EVALUATE --out OUT`'s files, and OUT (now free for the other runs)."""
    out = tmp_path_factory.mktemp("cli") / "report"
    return cli_evaluate(sfgm_bin, out), out


@pytest.fixture
def local_client():
    """A Dask cluster in this process, one worker thread: quick to start, for the tests that
    need no worker processes."""
    from distributed import Client
    with Client(processes=False, n_workers=1, threads_per_worker=1, dashboard_address=":0") as client:
        yield client


def sweep(*args):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([os.path.dirname(os.path.dirname(sfgm.__file__))] +
                                                      sys.path))
    return subprocess.run([sys.executable, "-m", "sfgm.sweep", *args], capture_output=True, text=True, env=env,
                          timeout=240)


def test_evaluate_call_writes_the_cli_s_files(expected):
    files, out = expected
    result = sfgm.evaluate(*EVALUATE[:2], out=out, policy=POLICY, trials=2, seed=5)
    assert files_of(out) == files
    shutil.rmtree(out)
    assert len(result.trials) == 2 * 2 * 4 and result.trials[0]["method"] == "ql-sfgm"
    assert str(out / "trials.csv") in result.files


def test_sweep_on_two_local_workers_writes_the_cli_s_files(expected):
    files, out = expected
    done = sweep("evaluate", *EVALUATE, "--out", str(out), "--workers", "2", "--batch", "3")
    assert done.returncode == 0, done.stderr
    assert files_of(out) == files  # trials.csv, report.md, families.md, the figures
    shutil.rmtree(out)
    assert "6/6 batches done" in done.stderr
    assert not os.path.exists(str(out) + ".sweep")


def test_a_sweep_resumes_from_its_kept_tasks(expected, local_client, capfd):
    files, out = expected
    from sfgm import sweep as module
    own = module.split_arguments(["evaluate", "--batch", "3"])[2]
    args = [*EVALUATE, "--out", str(out)]
    real = module.evaluate_task

    def flaky(args, inputs, key, begin, end):  # a first run whose worker is lost after three batches
        if begin >= 9:
            raise RuntimeError("worker lost")
        return real(args, inputs, key, begin, end)

    for task in (flaky, real):
        module.evaluate_task = task
        try:
            if task is flaky:
                with pytest.raises(RuntimeError, match="worker lost"):
                    module.sweep_evaluate(local_client, args, own, 1)
                kept = sorted(f for f in os.listdir(str(out) + ".sweep") if f.endswith(".task"))
                assert 1 <= len(kept) <= 3 and set(kept) <= {"000000-000003.task", "000003-000006.task",
                                                             "000006-000009.task"}
                assert not os.path.exists(out)
                capfd.readouterr()
            else:
                module.sweep_evaluate(local_client, args, own, 1)
        finally:
            module.evaluate_task = real
    assert "sweep: 6/6 batches done (%d kept from an earlier run)" % len(kept) in capfd.readouterr().err
    assert files_of(out) == files and not os.path.exists(str(out) + ".sweep")
    shutil.rmtree(out)


def test_train_sweep_writes_each_seed_s_files(sfgm_bin, tmp_path, local_client):
    args = [scenario("train_narrow.json"), "--episodes", "3", "--no-tune-baseline"]
    for s in (1, 2):
        run_cli(sfgm_bin, "train", *args, "--seed", str(s), "--out", str(tmp_path / ("cli.seed%d.policy" % s)))
    from sfgm import sweep as module
    own = module.split_arguments(["train"])[2]
    module.sweep_train(local_client, [*args, "--seeds", "1-2", "--out", str(tmp_path / "p.policy")], own, 1)
    assert not os.path.exists(tmp_path / "p.policy.sweep")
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


def test_guided_batches_cover_every_trial_once_large_first():
    from sfgm import sweep as module
    spans = module.batch_spans(840, 2)
    assert spans[0] == (0, 210) and spans[-1][1] == 840  # a quarter first: 1/(2 x workers)
    assert all(a[1] == b[0] for a, b in zip(spans, spans[1:]))  # contiguous, no trial twice
    sizes = [e - b for b, e in spans]
    assert sizes == sorted(sizes, reverse=True) and min(sizes[:-1]) == 14  # down to 840 / 64
    assert module.batch_spans(10, 2, batch=4) == [(0, 4), (4, 8), (8, 10)]
    assert module.batch_spans(3, 8) == [(0, 1), (1, 2), (2, 3)]
