"""A tabular Q-learner in numpy against sfgm.GuideEnv: the method of `sfgm train` (Sec. III-D,
Table II) written in Python. One table per parameter (state x 25 levels), each level chosen
epsilon-greedily (greedy: the best tried level) with epsilon 0.6 x 0.998^episode (floor 0.01), the action held while the
state is unchanged, Q(x, a) += eta (r + gamma max Q(x', .) - Q(x, a)) with eta = max(0.1, 1/n)
and gamma = 0.7 (the reward summed, discounted, over a held action), and the episodes
cycling over the training scenarios.

Its learning curve has the shape of `sfgm train`'s (POLICY.curve.csv): the return per episode
rises from the exploring start as epsilon decays. It prints the mean return and success per
block of episodes; with --compare CURVE.csv the CLI's curve for the same episodes beside it.

    PYTHONPATH=build/python python3 app/python/examples/q_learning.py --episodes 300 \
        scenarios/train_indoor.json scenarios/train_outdoor.json scenarios/train_narrow.json
"""
import argparse
import csv

import numpy as np

import sfgm

LEVELS = sfgm.LEVEL_COUNT


class Tables:
    """Q and update counts per parameter, stored per visited state (most of the 43,200 are never seen)."""

    def __init__(self):
        self.q, self.n = {}, {}

    def row(self, state):
        if state not in self.q:
            self.q[state] = np.zeros((12, LEVELS))
            self.n[state] = np.zeros((12, LEVELS), dtype=np.int64)
        return self.q[state], self.n[state]

    def select(self, state, epsilon, rng):
        q, n = self.row(state)
        greedy = np.where(n > 0, q, -np.inf).argmax(axis=1)  # untried levels: the first, level 1
        greedy = np.where((n > 0).any(axis=1), greedy, LEVELS // 2)  # nothing tried: the mid level
        explore = rng.random(12) < epsilon
        return np.where(explore, rng.integers(0, LEVELS, 12), greedy) + 1  # levels 1..25

    def update(self, state, levels, target, eta=0.1):
        """Each table's entry of its chosen level towards target (12 values, or one for all)."""
        q, n = self.row(state)
        rows, a = np.arange(12), levels - 1
        n[rows, a] += 1
        rate = np.maximum(eta, 1.0 / n[rows, a])
        q[rows, a] += rate * (target - q[rows, a])


def max_tried(tables, state):
    """Each table's best Q over the levels tried in `state` (0 where none was)."""
    q, n = tables.row(state)
    best = np.where(n > 0, q, -np.inf).max(axis=1)
    return np.where(np.isfinite(best), best, 0.0)


def episode(env, tables, epsilon, rng, seed, gamma=0.7):
    """One training episode; its return as the curve counts it (eq. 21) and its success."""
    obs, _ = env.reset(seed=seed)
    state = int(obs["state"][0])
    levels = tables.select(state, epsilon, rng)
    held, held_discount, discount, ret = 0.0, 1.0, 1.0, 0.0
    while True:
        obs, reward, terminated, truncated, info = env.step(levels)
        nxt, done = int(obs["state"][0]), terminated or truncated
        held += held_discount * reward
        held_discount *= gamma
        discount *= gamma
        r_success = info["reward_terms"]["r_success"]
        ret += discount * (reward - r_success) + r_success
        if done or nxt != state:  # the action is held while the state is unchanged
            future = np.zeros(12) if done else max_tried(tables, nxt)
            tables.update(state, levels, held + held_discount * future)
            held, held_discount, state = 0.0, 1.0, nxt
            if done:
                return ret, info["status"] == "success"
            levels = tables.select(state, epsilon, rng)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenarios", nargs="+")
    p.add_argument("--episodes", type=int, default=300)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--block", type=int, default=50, help="episodes per printed row")
    p.add_argument("--compare", help="a `sfgm train` curve.csv to print beside")
    a = p.parse_args()
    envs = [sfgm.GuideEnv(s) for s in a.scenarios]
    tables, rng = Tables(), np.random.default_rng(a.seed)
    returns, successes = [], []
    for e in range(a.episodes):
        epsilon = max(0.01, 0.6 * 0.998 ** e)
        r, ok = episode(envs[e % len(envs)], tables, epsilon, rng, seed=a.seed * 100003 + e)
        returns.append(r)
        successes.append(ok)
    cli = None
    if a.compare:
        with open(a.compare) as f:
            cli = [(float(row["return"]), row["success"] == "1") for row in csv.DictReader(f)]
    print("episodes      python: mean return  success %" + ("   sfgm train: mean return  success %" if cli else ""))
    for b in range(0, a.episodes, a.block):
        line = "%5d-%-5d %20.1f %10.0f" % (b + 1, min(a.episodes, b + a.block), np.mean(returns[b:b + a.block]),
                                           100 * np.mean(successes[b:b + a.block]))
        if cli and b < len(cli):
            part = cli[b:b + a.block]
            line += " %25.1f %10.0f" % (np.mean([r for r, _ in part]), 100 * np.mean([s for _, s in part]))
        print(line)
    print("%d states visited" % len(tables.q))


if __name__ == "__main__":
    main()
