"""Small numpy-only stand-ins for Gymnasium's Box and Discrete spaces.

They are used only when Gymnasium cannot be imported, so that the environments still
work on a machine without it; with Gymnasium present the environments use its spaces.
"""

import numpy as np


class Discrete:
    """The integers 0 .. n-1."""

    def __init__(self, n, seed=None):
        self.n = int(n)
        self.shape = ()
        self.dtype = np.dtype(np.int64)
        self.np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        """Reseeds sample()'s generator."""
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """An action drawn uniformly from 0 .. n - 1."""
        return np.int64(self.np_random.integers(self.n))

    def contains(self, x):
        """Whether `x` is an integer in 0 .. n - 1 (a bool is not)."""
        return isinstance(x, (int, np.integer)) and not isinstance(x, bool) and 0 <= x < self.n

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return f"Discrete({self.n})"


class Box:
    """Real vectors of a fixed shape between low and high (either may be infinite)."""

    def __init__(self, low, high, shape, dtype=np.float64, seed=None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)
        self.np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        """Reseeds sample()'s generator."""
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """A vector inside the box, drawn as Gymnasium's Box draws: uniform where both
        sides are bounded, low + exponential or high - exponential where one is, standard
        normal where neither is."""
        low, high = self.low.astype(np.float64), self.high.astype(np.float64)
        has_low, has_high = np.isfinite(low), np.isfinite(high)
        x = self.np_random.standard_normal(self.shape)
        both = has_low & has_high
        x[both] = self.np_random.uniform(low[both], high[both])
        only_low, only_high = has_low & ~has_high, has_high & ~has_low
        x[only_low] = low[only_low] + self.np_random.exponential(size=int(only_low.sum()))
        x[only_high] = high[only_high] - self.np_random.exponential(size=int(only_high.sum()))
        return x.astype(self.dtype)

    def contains(self, x):
        """Whether `x` has the shape and lies within low and high."""
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"
