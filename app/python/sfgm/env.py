"""GuideEnv: one guided episode with Gymnasium's API (reset/step, spaces, terminated/truncated)."""
from . import _sfgm
from . import spaces


class GuideEnv:
    """The guide robot of the scenario, its 12 SFGM/PID parameters chosen by the caller each
    decision (10 Hz).

    scenario: a scenario file (str or os.PathLike) or its parsed JSON (a dict). A refused
        scenario raises sfgm.FileError (a ValueError) naming the file, the place and the problem.
    lrf: "analytic" (default) or "box2d", the LRF scan (as `sfgm run --lrf-reference`).
    max_steps: decisions after which an episode is truncated (None: the scenario's time limit).
    record: keep every frame, as `sfgm run` does, for info["trajectory_hash"] (default). False
        skips the recording and the hash (some 7 % of a step):
        the same episodes, no trajectory_hash.

    action: 12 integer levels 1..25 in parameter_names() order (Table II); mid_levels() is the
        fixed-parameter default of `sfgm run`.
    reward: the step reward (eq. 19-20 plus the guide terms; info["reward_terms"] has each term).
    terminated: success, collision or partner lost; truncated: the time limit or max_steps.
    info["trajectory_hash"] (once the episode is over, when recording) is `sfgm run --json`'s
    trajectory_hash for the same scenario, seed and levels, bit for bit.
    """

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, scenario, *, lrf="analytic", max_steps=None, record=True):
        self._episode = _sfgm._Episode(scenario, lrf, max_steps, record)
        self.observation_space = spaces.observation_space(self._episode.fields())
        self.action_space = spaces.action_space()
        self.max_steps = max_steps
        self.spec = None
        # The extension's step itself, not a Python method calling it: one call less per step.
        self.step = self._episode.step

    @property
    def scenario_name(self):
        return self._episode.scenario_name

    def reset(self, *, seed=None, options=None):
        """Starts an episode: of `seed`, or without one the next of the sequence a seeded reset
        started (the scenario's seed before any): s, s + 1, s + 2, ... Returns (obs, info).
        options is accepted for the API and unused."""
        if seed is not None and (not isinstance(seed, int) or seed < 0):
            raise ValueError(f"seed must be a non-negative int, not {seed!r}")
        return self._episode.reset(seed)

    def step(self, action):
        """One decision with these 12 levels: (obs, reward, terminated, truncated, info)."""
        return self._episode.step(action)

    @staticmethod
    def mid_levels():
        """Level 13 of 25 for all 12 parameters (the fixed-parameter default)."""
        import numpy as np
        return np.asarray(_sfgm.mid_levels(), dtype=np.int64)

    def render(self):
        return None

    def close(self):
        pass

    @property
    def unwrapped(self):
        return self

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


def gymnasium_env(scenario, *, lrf="analytic", max_steps=None, record=True):
    """The same environment as a gymnasium.Env subclass with gymnasium spaces (a Dict of Box
    observations, a Box action of 12 int64 levels 1..25). Raises ImportError when gymnasium is
    not installed."""
    import gymnasium

    class GymGuideEnv(gymnasium.Env):
        metadata = {"render_modes": []}

        def __init__(self):
            self._env = GuideEnv(scenario, lrf=lrf, max_steps=max_steps, record=record)
            self.observation_space = gymnasium.spaces.Dict({
                k: gymnasium.spaces.Box(s.low, s.high, s.shape, s.dtype)
                for k, s in self._env.observation_space.items()})
            a = self._env.action_space
            self.action_space = gymnasium.spaces.Box(a.low, a.high, a.shape, a.dtype)

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            return self._env.reset(seed=seed, options=options)

        def step(self, action):
            return self._env.step(action)

    return GymGuideEnv()
