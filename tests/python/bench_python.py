"""Speed of the Python module against the CLI, as ratios measured in one run (a busy machine
moves both sides alike). Not a test: the figures are read by people (docs/PYTHON.md, README).

    PYTHONPATH=build/python /usr/bin/python3 tests/python/bench_python.py [--quick]

1. GuideEnv.step (mid levels, from Python) against `sfgm bench`'s decision loop (nothing
   recorded) and against the loop of `sfgm run --json` (every frame recorded, each episode's
   trajectory_hash computed, as GuideEnv does), on the same scenario, in decisions per CPU
   second of one process (robust on a busy machine), and in wall-clock decisions per second
   against `sfgm bench` itself.
2. VectorEnv of 4 and of 8 episodes on 2 threads against 1 thread: pairs of runs back to back,
   the median ratio and its spread, with the CPU each run got (a ratio near 1 with 2 threads
   getting no more CPU than 1 means the machine had no second core to give, not a serial part;
   on Linux's autogroup scheduling a busy machine gives a session its share whatever its
   threads).
3. python3 -m sfgm.sweep evaluate on a LocalCluster of 2 workers against
   sfgm evaluate --threads 2, the same arguments: the trials' time (each command's own) and the
   wall time (the sweep's includes starting and stopping the cluster), on the 70 validation
   scenarios x 4 methods x 3 trials, then x 10 trials (where the cluster's start matters less).
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import sfgm

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SFGM = os.environ.get("SFGM_BIN", os.path.join(ROOT, "build", "bin", "sfgm"))


def env_rate(path, seconds, clock=time.perf_counter, record=True):
    env = sfgm.GuideEnv(path, record=record)
    mid = env.mid_levels()
    steps, start, seed = 0, clock(), 1
    while clock() - start < seconds:
        env.reset(seed=seed)
        seed += 1
        done = False
        while not done:
            _, _, terminated, truncated, _ = env.step(mid)
            steps += 1
            done = terminated or truncated
    return steps / (clock() - start)


def cpu_rates(path, seconds, rounds):
    """Decisions per CPU second of GuideEnv.step and of `sfgm bench`'s own loop (without and with
    frames recorded), interleaved in one process: the best round of each."""
    best = {"GuideEnv.step": 0.0, "sfgm bench loop": 0.0, "sfgm run loop (frames, hash)": 0.0}
    for _ in range(rounds):
        best["GuideEnv.step"] = max(best["GuideEnv.step"], env_rate(path, seconds, time.process_time))
        best["GuideEnv.step, record=False"] = max(best.get("GuideEnv.step, record=False", 0.0),
                                                  env_rate(path, seconds, time.process_time, record=False))
        for name, as_run in (("sfgm bench loop", False), ("sfgm run loop (frames, hash)", True)):
            decisions, cpu, _ = sfgm._sfgm._bench_decisions(path, seconds, as_run)
            best[name] = max(best[name], decisions / cpu)
    return best


def bench_rate(path, seconds):
    out = subprocess.run([SFGM, "bench", path, "--json", "--seconds", str(seconds)], capture_output=True, text=True,
                         check=True).stdout
    entry = next(iter(json.loads(out).values()))
    return entry.get("decisions_per_s") or entry.get("steps_per_s"), entry


def vector_pairs(paths, n, seconds, rounds):
    """VectorEnv(n) on 1 thread and on 2 threads back to back, `rounds` times (the order swapped
    every round): each pair's ratio, with each run's wall-clock steps/s and the CPU the process got
    (CPU s per wall s: near 2 only if the machine had two free cores for the 2 threads)."""
    pairs = []
    for r in range(rounds):
        order = (1, 2) if r % 2 == 0 else (2, 1)
        runs = {threads: vector_rate(paths, n, threads, seconds) for threads in order}
        pairs.append(runs)
    return pairs


def vector_rate(paths, n, threads, seconds):
    """(steps/s, CPU s per wall s, share of batches the pool ran on the caller's thread alone)."""
    venv = sfgm.VectorEnv(paths, n, seed=1, threads=threads)
    venv.reset()
    actions = np.full((n, 12), 13)
    steps, solo, pool = 0, 0, venv._episodes
    solo_of = (lambda: pool.solo) if hasattr(pool, "solo") else (lambda: False)  # older builds: none
    start, cpu = time.perf_counter(), time.process_time()
    while time.perf_counter() - start < seconds:
        venv.step(actions)
        solo += solo_of()
        steps += 1
    wall = time.perf_counter() - start
    return n * steps / wall, (time.process_time() - cpu) / wall, solo / steps


def print_vector_pairs(n, pairs):
    ratios = sorted(p[2][0] / p[1][0] for p in pairs)
    median = statistics.median(ratios)
    print(f"VectorEnv({n}), 2 threads / 1 thread: median {median:.2f}x, spread {ratios[0]:.2f}-{ratios[-1]:.2f}x "
          f"over {len(pairs)} pairs")
    for p in pairs:
        (r1, c1, _), (r2, c2, solo) = p[1], p[2]
        print(f"  1 thread {r1:7.0f} steps/s (CPU {c1:.2f}), 2 threads {r2:7.0f} steps/s (CPU {c2:.2f}, "
              f"{100 * solo:.0f} % of batches solo) -> {r2 / r1:.2f}x")


def evaluate_times(args):
    """(CLI wall s, its trials' s, sweep wall s, its trials' s, files identical)."""
    tmp = tempfile.mkdtemp(prefix="sfgm-bench-")
    out = os.path.join(tmp, "report")
    start = time.perf_counter()
    cli = subprocess.run([SFGM, "evaluate", *args, "--threads", "2", "--out", out], check=True,
                         capture_output=True, text=True).stdout
    cli_s = time.perf_counter() - start
    cli_trials_s = float(re.search(r"trials in ([0-9.]+) s wall", cli).group(1))
    expected = {f: open(os.path.join(out, f), "rb").read() for f in os.listdir(out)}
    shutil.rmtree(out)
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "sfgm.sweep", "evaluate", *args, "--out", out, "--workers", "2"],
                          check=True, capture_output=True, text=True)
    dask_s = time.perf_counter() - start
    dask_trials_s = float(re.findall(r"batches done .*, ([0-9.]+) s", done.stderr)[-1])
    same = expected == {f: open(os.path.join(out, f), "rb").read() for f in os.listdir(out)}
    shutil.rmtree(tmp)
    return cli_s, cli_trials_s, dask_s, dask_trials_s, same


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--quick", action="store_true")
    p.add_argument("--vector-only", action="store_true", help="only the VectorEnv pairs")
    p.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "test_indoor.json"))
    a = p.parse_args()
    s, rounds = (1, 2) if a.quick else (2, 4)
    print(f"{os.cpu_count()} CPUs, load average before: %.1f %.1f %.1f" % os.getloadavg())
    if not a.vector_only:
        guide_env_rates(a.scenario, s, rounds)
    paths = [os.path.join(ROOT, "scenarios", n) for n in ("test_indoor.json", "test_narrow.json")]
    for n in (4, 8):
        print_vector_pairs(n, vector_pairs(paths, n, s / 2, 2 * rounds))
        print("  load average: %.1f %.1f %.1f" % os.getloadavg())
    if not a.vector_only:
        sweep_times(a.quick)
    print("load average after: %.1f %.1f %.1f" % os.getloadavg())


def guide_env_rates(scenario, s, rounds):
    rates = cpu_rates(scenario, s, rounds)
    ref = rates["sfgm bench loop"]
    for name, rate in rates.items():
        print(f"{name:34s} {rate:9.0f} decisions per CPU s  ({100 * rate / ref:.0f} % of sfgm bench's loop)")
    wall = env_rate(scenario, s)
    cli, _ = bench_rate(scenario, 2 * s)
    print(f"wall clock: GuideEnv.step {wall:.0f} decisions/s, sfgm bench {cli:.0f} decisions/s ({100 * wall / cli:.0f} %)")


def sweep_times(quick):
    folder = os.path.join(ROOT, "scenarios", "validation")
    scenarios = sorted(os.path.join(folder, f) for f in os.listdir(folder))[:(12 if quick else 70)]
    for trials in (["2"] if quick else ["3", "10"]):
        args = scenarios + ["--policy", os.path.join(ROOT, "assets", "ql-sfgm.policy"), "--trials", trials, "--seed",
                            "1"]
        cli_s, cli_t, dask_s, dask_t, same = evaluate_times(args)
        n = len(scenarios) * 4 * int(trials)
        print(f"evaluate {n} trials ({len(scenarios)} validation scenarios x 4 methods x {trials}):")
        print(f"  sfgm evaluate --threads 2: {cli_s:.1f} s wall, trials {cli_t:.1f} s ({n / cli_t:.1f} trials/s)")
        print(f"  sfgm.sweep, 2 local workers: {dask_s:.1f} s wall (cluster start and stop included), trials "
              f"{dask_t:.1f} s ({n / dask_t:.1f} trials/s) -> trials {100 * (dask_t / cli_t - 1):+.0f} %, "
              f"wall {100 * (dask_s / cli_s - 1):+.0f} %; files identical: {same}")


if __name__ == "__main__":
    main()
