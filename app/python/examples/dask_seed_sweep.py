"""A sweep over seeds on Dask: each seed's episode (mid levels and random levels) is one task on
a LocalCluster of 2 workers, or on a running cluster (--scheduler tcp://HOST:PORT). Prints the
success rate of each and the trajectory hashes, which do not depend on where a task ran.

    PYTHONPATH=build/python python3 app/python/examples/dask_seed_sweep.py scenarios/test_narrow.json --seeds 16

For `sfgm evaluate` / `sfgm train --seeds` themselves on a cluster, see python3 -m sfgm.sweep.
"""
import argparse

import numpy as np


def play(scenario_text, seed, policy):
    """One episode of `policy` ("mid" or "random"); runs on a worker."""
    import json
    import sfgm
    env = sfgm.GuideEnv(json.loads(scenario_text))
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    while True:
        action = env.mid_levels() if policy == "mid" else env.action_space.sample(rng)
        _, _, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            return {"seed": seed, "policy": policy, "status": info["status"], "hash": info["trajectory_hash"]}


def main():
    from distributed import Client, LocalCluster, as_completed
    p = argparse.ArgumentParser()
    p.add_argument("scenario")
    p.add_argument("--seeds", type=int, default=16)
    p.add_argument("--scheduler")
    p.add_argument("--workers", type=int, default=2)
    a = p.parse_args()
    text = open(a.scenario).read()  # sent to the workers: they need no copy of the file
    client = Client(a.scheduler) if a.scheduler else Client(
        LocalCluster(n_workers=a.workers, threads_per_worker=1, dashboard_address=":0"))
    futures = [client.submit(play, text, s, pol, pure=False) for s in range(a.seeds) for pol in ("mid", "random")]
    results = []
    for i, f in enumerate(as_completed(futures), 1):
        results.append(f.result())
        print(f"\r{i}/{len(futures)} episodes", end="", flush=True)
    print()
    for pol in ("mid", "random"):
        mine = sorted((r for r in results if r["policy"] == pol), key=lambda r: r["seed"])
        print(f"{pol:7s} success {100 * np.mean([r['status'] == 'success' for r in mine]):5.1f} %  hashes "
              + " ".join("%016x" % r["hash"] for r in mine[:4]) + " ...")
    client.close()


if __name__ == "__main__":
    main()
