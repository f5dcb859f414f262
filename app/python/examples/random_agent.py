"""A random agent: uniform random levels every decision on one scenario, a few episodes.

    PYTHONPATH=build/python python3 app/python/examples/random_agent.py scenarios/test_narrow.json
"""
import sys
import time

import numpy as np

import sfgm


def main(path, episodes=3, seed=1):
    env = sfgm.GuideEnv(path)
    rng = np.random.default_rng(seed)
    steps, start = 0, time.perf_counter()
    for episode in range(episodes):
        obs, info = env.reset(seed=seed + episode)
        episode_return, done = 0.0, False
        while not done:
            obs, reward, terminated, truncated, info = env.step(env.action_space.sample(rng))
            episode_return += reward
            steps += 1
            done = terminated or truncated
        print(f"episode {episode}: seed {info['seed']}, {info['status']} after {info['decisions']} decisions "
              f"({info['time_s']:.1f} s), return {episode_return:.1f}, trajectory_hash {info['trajectory_hash']}")
    print(f"{steps / (time.perf_counter() - start):.0f} steps/s")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "scenarios/test_narrow.json")
