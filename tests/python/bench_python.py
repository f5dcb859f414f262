"""Speed of the Python module against the CLI, as ratios measured in one run (a busy machine
moves both sides alike). Not a test: the figures are read by people (docs/PYTHON.md, README).

    PYTHONPATH=build/python /usr/bin/python3 tests/python/bench_python.py [--quick]

1. GuideEnv.step (mid levels, from Python) against `sfgm bench` (the CLI's own decision loop,
   nothing recorded) and against `sfgm run` (the same loop recording every frame, as GuideEnv
   does for its trajectory_hash), on the same scenario, in decisions per second.
2. VectorEnv of 4 episodes on 2 threads against 1 thread.
3. python3 -m sfgm.sweep evaluate on a LocalCluster of 2 workers against
   sfgm evaluate --threads 2, the same arguments, wall time (cluster start included).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

import sfgm

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SFGM = os.environ.get("SFGM_BIN", os.path.join(ROOT, "build", "bin", "sfgm"))


def env_rate(path, seconds):
    env = sfgm.GuideEnv(path)
    mid = env.mid_levels()
    steps, start, seed = 0, time.perf_counter(), 1
    while time.perf_counter() - start < seconds:
        env.reset(seed=seed)
        seed += 1
        done = False
        while not done:
            _, _, terminated, truncated, _ = env.step(mid)
            steps += 1
            done = terminated or truncated
    return steps / (time.perf_counter() - start)


def bench_rate(path, seconds):
    out = subprocess.run([SFGM, "bench", path, "--json", "--seconds", str(seconds)], capture_output=True, text=True,
                         check=True).stdout
    entry = next(iter(json.loads(out).values()))
    return entry.get("decisions_per_s") or entry.get("steps_per_s"), entry


def run_rate(path, episodes):
    decisions, start = 0, time.perf_counter()
    for seed in range(1, episodes + 1):
        out = subprocess.run([SFGM, "run", path, "--seed", str(seed), "--json"], capture_output=True, text=True,
                             check=True).stdout
        decisions += json.loads(out)["frames"] - 1
    return decisions / (time.perf_counter() - start)


def vector_rate(paths, threads, seconds):
    venv = sfgm.VectorEnv(paths, 4, seed=1, threads=threads)
    venv.reset()
    actions = np.full((4, 12), 13)
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        venv.step(actions)
        steps += 4
    return steps / (time.perf_counter() - start)


def evaluate_times(args):
    tmp = tempfile.mkdtemp(prefix="sfgm-bench-")
    out = os.path.join(tmp, "report")
    start = time.perf_counter()
    subprocess.run([SFGM, "evaluate", *args, "--threads", "2", "--out", out], check=True, capture_output=True)
    cli = time.perf_counter() - start
    expected = {f: open(os.path.join(out, f), "rb").read() for f in os.listdir(out)}
    shutil.rmtree(out)
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "sfgm.sweep", "evaluate", *args, "--out", out, "--workers", "2"],
                   check=True, capture_output=True)
    dask = time.perf_counter() - start
    same = expected == {f: open(os.path.join(out, f), "rb").read() for f in os.listdir(out)}
    shutil.rmtree(tmp)
    return cli, dask, same


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--quick", action="store_true")
    p.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "test_indoor.json"))
    a = p.parse_args()
    s = 2 if a.quick else 6
    print("load average before: %.1f %.1f %.1f" % os.getloadavg())
    py = env_rate(a.scenario, s)
    cli, entry = bench_rate(a.scenario, s)
    run = run_rate(a.scenario, 2 if a.quick else 5)
    print(f"GuideEnv.step         {py:9.0f} decisions/s")
    print(f"sfgm bench            {cli:9.0f} decisions/s  -> GuideEnv {100 * py / cli:.0f} %")
    print(f"sfgm run (recording)  {run:9.0f} decisions/s  -> GuideEnv {100 * py / run:.0f} %")
    paths = [os.path.join(ROOT, "scenarios", n) for n in ("test_indoor.json", "test_narrow.json")]
    one, two = vector_rate(paths, 1, s), vector_rate(paths, 2, s)
    print(f"VectorEnv(4) 1 thread {one:9.0f} steps/s, 2 threads {two:.0f} steps/s -> {two / one:.2f}x")
    trials = "3" if a.quick else "8"
    args = [os.path.join(ROOT, "scenarios", n) for n in ("test_indoor.json", "test_outdoor.json", "test_narrow.json")]
    args += ["--policy", os.path.join(ROOT, "assets", "ql-sfgm.policy"), "--trials", trials, "--seed", "1"]
    cli_s, dask_s, same = evaluate_times(args)
    print(f"evaluate {trials} trials x 3 scenarios x 4 methods: sfgm evaluate --threads 2 {cli_s:.1f} s, "
          f"sweep on 2 workers {dask_s:.1f} s -> {100 * (dask_s / cli_s - 1):+.0f} %, files identical: {same}")
    print("load average after: %.1f %.1f %.1f" % os.getloadavg())


if __name__ == "__main__":
    main()
