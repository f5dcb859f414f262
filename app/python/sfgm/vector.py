"""VectorEnv: n guided episodes stepped together on C++ threads (Gymnasium's vector API)."""
import os

from . import _sfgm
from . import spaces


class VectorEnv:
    """n episodes of `scenarios` (episode i plays scenarios[i % len(scenarios)]), stepped
    together on `threads` C++ threads (default: os.cpu_count(), at most n) without the GIL.

    Episode i's seeds are seed + i, then seed + i + n, seed + i + 2n, ... for its following
    episodes: the results do not depend on the thread count.
    step(actions) takes an (n, 12) array of levels and returns batched arrays
    (obs dict of (n, ...) arrays, rewards (n,), terminated (n,), truncated (n,), info).
    Auto-reset: an episode that ends is reset at once; its row of obs is then the new episode's
    first observation, and info holds, for the rows where info["_final_observation"] is True,
    info["final_observation"] (the ended episode's last observation), info["trajectory_hash"]
    and info["seed"] (0 elsewhere; the hash 0 also without recording, record=False as GuideEnv's).
    In a step where no episode ended, info["final_observation"] is one read-only dict of zeros,
    the same every such step (no row of it is marked).
    info["status"] indexes sfgm.STATUS_NAMES.
    Threads help only when they get cores: while they do not (a loaded machine), the calling
    thread steps the batches alone and tries the others again now and then, with the same results.
    """

    def __init__(self, scenarios, n, seed=0, *, threads=None, lrf="analytic", max_steps=None, record=True):
        if isinstance(scenarios, (str, os.PathLike, dict)):
            scenarios = [scenarios]
        threads = threads if threads is not None else min(n, os.cpu_count() or 1)
        self._episodes = _sfgm._VectorEpisodes(list(scenarios), n, seed, threads, lrf, max_steps, record)
        self.num_envs = n
        self.threads = self._episodes.threads
        probe = _sfgm._Episode(scenarios[0], lrf, max_steps, False)
        self.single_observation_space = spaces.observation_space(probe.fields())
        self.single_action_space = spaces.action_space()
        self.observation_space = spaces.observation_space(probe.fields(), batch=n)
        self.action_space = spaces.action_space(batch=n)

    def reset(self, *, seed=None, options=None):
        """Resets every episode (to the seeds of `seed`, when given). Returns (obs, info)."""
        return self._episodes.reset(seed), {}

    def step(self, actions):
        return self._episodes.step(actions)

    def close(self):
        pass
