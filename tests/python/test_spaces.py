"""The numpy-only stand-ins for Gymnasium's spaces (testbed.spaces), used where Gymnasium
cannot be imported: a Box with bounded, half-bounded and open sides samples inside itself,
as Gymnasium's does, and its contains() checks the bounds."""

import numpy as np

from testbed import spaces


def test_a_box_samples_inside_its_bounds_on_every_kind_of_side():
    low = np.array([0.0, -np.inf, -1.0, -np.inf])
    high = np.array([np.inf, 2.0, 1.0, np.inf])
    box = spaces.Box(low, high, shape=(4,), dtype=np.float32, seed=5)
    draws = np.array([box.sample() for _ in range(2000)])
    assert draws.dtype == np.float32
    assert all(box.contains(x) for x in draws)
    # Each side is actually drawn from: below a low-only side's bound nothing, and the
    # two-sided one spreads over its range (uniform: about a quarter above 0.5).
    assert draws[:, 0].min() >= 0.0 and draws[:, 1].max() <= 2.0
    assert 0.2 < np.mean(draws[:, 2] > 0.5) < 0.3
    assert draws[:, 3].min() < -1.0 < 1.0 < draws[:, 3].max()


def test_contains_checks_shape_and_bounds():
    box = spaces.Box(np.zeros(2), np.array([1.0, np.inf]), shape=(2,))
    assert box.contains(np.array([0.5, 1e9]))
    assert not box.contains(np.array([-0.1, 0.0]))
    assert not box.contains(np.array([1.5, 0.0]))
    assert not box.contains(np.zeros(3))
