"""The observation and action spaces: small classes with Gymnasium's Box/Dict attributes
(shape, dtype, low, high, sample, contains), so no Gymnasium install is needed."""
import numpy as np


class Box:
    """Values of `shape` and `dtype` within [low, high] (per element)."""

    def __init__(self, low, high, shape, dtype):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.full(self.shape, low, dtype=self.dtype) if np.isscalar(low) else np.asarray(low, self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype) if np.isscalar(high) else np.asarray(high, self.dtype)

    def sample(self, rng=None):
        """A uniform draw from `rng` (a numpy Generator; a fresh unseeded one when None).
        Integers in [low, high]; floats in [low, high] where bounded, else standard normal."""
        rng = rng if rng is not None else np.random.default_rng()
        if np.issubdtype(self.dtype, np.integer):
            return rng.integers(self.low, self.high, size=self.shape, endpoint=True, dtype=self.dtype)
        bounded = np.isfinite(self.low) & np.isfinite(self.high)
        low = np.where(bounded, self.low, 0.0)
        high = np.where(bounded, self.high, 1.0)
        draw = rng.uniform(low, high, size=self.shape)
        return np.where(bounded, draw, rng.standard_normal(self.shape)).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Dict:
    """A dict of named Box spaces (the observation)."""

    def __init__(self, spaces):
        self.spaces = dict(spaces)

    def __getitem__(self, key):
        return self.spaces[key]

    def keys(self):
        return self.spaces.keys()

    def items(self):
        return self.spaces.items()

    def sample(self, rng=None):
        rng = rng if rng is not None else np.random.default_rng()
        return {k: s.sample(rng) for k, s in self.spaces.items()}

    def contains(self, x):
        return isinstance(x, dict) and x.keys() == self.spaces.keys() and all(
            s.contains(x[k]) for k, s in self.spaces.items())

    __contains__ = contains

    @property
    def shape(self):
        return None

    @property
    def dtype(self):
        return None

    @property
    def low(self):
        return {k: s.low for k, s in self.spaces.items()}

    @property
    def high(self):
        return {k: s.high for k, s in self.spaces.items()}

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k}: {s!r}" for k, s in self.spaces.items()) + ")"


def observation_space(fields, batch=None):
    """The Dict space of the fields _Episode.fields() lists (with a leading batch axis of `batch`)."""
    lead = () if batch is None else (batch,)
    return Dict({name: Box(low, high, lead + (length,), dtype) for name, dtype, length, low, high in fields})


def action_space(batch=None):
    """12 levels 1..25 (Table II), int64."""
    from ._sfgm import LEVEL_COUNT
    lead = () if batch is None else (batch,)
    return Box(1, LEVEL_COUNT, lead + (12,), np.int64)
