"""Gymnasium's conventions, tried with its own wrappers and factories (../shared/python,
1.3.0): the episode index is info["episode_index"], so RecordEpisodeStatistics (single and
vector) and make_vec(wrappers=[...]) work; each id has a vector_entry_point; Acrobot-v1
carries Gymnasium's spec; observation spaces carry every bound the task knows."""

import warnings

import numpy as np
import pytest

import testbed

gymnasium = pytest.importorskip(
    "gymnasium", reason="Gymnasium is not importable (put ../shared/python on PYTHONPATH)")
from gymnasium.wrappers import RecordEpisodeStatistics  # noqa: E402
from gymnasium.wrappers.vector import RecordEpisodeStatistics as RecordVectorStatistics  # noqa: E402


def test_acrobot_v1_carries_gymnasiums_spec():
    ours, theirs = gymnasium.spec("testbed/Acrobot-v1"), gymnasium.spec("Acrobot-v1")
    assert ours.max_episode_steps == theirs.max_episode_steps == 500
    assert ours.reward_threshold == theirs.reward_threshold == -100.0


@pytest.mark.parametrize("env_id", ["testbed/Keepaway-v2", "testbed/Acrobot-v1"])
def test_record_episode_statistics_on_one_environment(env_id):
    env = RecordEpisodeStatistics(gymnasium.make(env_id))
    env.reset(seed=3)
    total, steps = 0.0, 0
    while True:
        _, reward, terminated, truncated, info = env.step(0)
        total, steps = total + reward, steps + 1
        if terminated or truncated:
            break
    assert info["episode"]["l"] == steps
    assert info["episode"]["r"] == pytest.approx(total)
    env.close()


def test_record_episode_statistics_on_the_vector():
    envs = RecordVectorStatistics(testbed.vector.make("testbed/Acrobot-v1", 3, threads=2))
    envs.reset(seed=1)
    returns, finished = np.zeros(3), []
    rng = np.random.default_rng(0)
    while len(finished) < 3:
        _, rewards, terminated, truncated, info = envs.step(rng.integers(0, 3, size=3))
        returns += rewards
        for i in np.flatnonzero(terminated | truncated):
            assert info["episode"]["r"][i] == pytest.approx(returns[i])
            finished.append(i)
            returns[i] = 0.0
    envs.close()


def test_make_vec_with_wrappers_and_with_the_vector_entry_point():
    sync = gymnasium.make_vec("testbed/Keepaway-v2", 2, vectorization_mode="sync",
                              wrappers=[RecordEpisodeStatistics])
    sync.reset(seed=2)
    for _ in range(50):
        sync.step(np.zeros(2, dtype=np.int64))
    sync.close()
    for env_id in ("testbed/Acrobot-v1", "testbed/Keepaway-v2"):
        envs = gymnasium.make_vec(env_id, 4, vectorization_mode="vector_entry_point", threads=2)
        assert isinstance(envs.unwrapped, testbed.vector.VectorEnv), env_id
        _, info = envs.reset(seed=5)
        assert list(info["episode_index"]) == [0, 1, 2, 3]
        envs.close()
    with pytest.raises(ValueError, match="max_episode_steps=200.*500 steps"):
        gymnasium.make_vec("testbed/Acrobot-v1", 2, vectorization_mode="vector_entry_point",
                           max_episode_steps=200)


# The bounds each id's observation space carries (sims' observation_bounds): finite where
# the task knows one, and the finite sides Gymnasium's checker would otherwise warn of.
BOUNDED = {
    "testbed/Acrobot-v1": (np.array([-1, -1, -1, -1, -4 * np.pi, -9 * np.pi], np.float32),
                           np.array([1, 1, 1, 1, 4 * np.pi, 9 * np.pi], np.float32)),
    "testbed/AcrobotHeight-v1": (np.array([-np.pi, -np.pi, -4 * np.pi, -9 * np.pi]),
                                 np.array([np.pi, np.pi, 4 * np.pi, 9 * np.pi])),
    "testbed/Keepaway-v2": (np.zeros(13), np.array([np.inf] * 11 + [np.pi] * 2)),
    "testbed/DoublePole-v1": (np.full(6, -np.inf), np.full(6, np.inf)),
}


@pytest.mark.parametrize("env_id", sorted(BOUNDED))
def test_observation_spaces_carry_the_known_bounds_and_hold_every_observation(env_id):
    env = gymnasium.make(env_id)
    space = env.observation_space
    low, high = BOUNDED[env_id]
    assert space.dtype == low.dtype
    np.testing.assert_array_equal(space.low, low)
    np.testing.assert_array_equal(space.high, high)
    # Random actions from seeded starts: every observation, the terminal ones included.
    rng = np.random.default_rng(4)
    for episode in range(3):
        obs, _ = env.reset(seed=episode)
        assert obs in space
        for _ in range(300):
            obs, _, terminated, truncated, _ = env.step(int(rng.integers(env.action_space.n)))
            assert obs in space, (episode, obs)
            if terminated or truncated:
                break
    env.close()
    vector = testbed.vector.make(env_id, 2)
    assert vector.single_observation_space == space
    vector.close()


def test_the_checker_no_longer_warns_of_bounds_that_are_known():
    from gymnasium.utils.env_checker import check_env

    for env_id in ("testbed/Acrobot-v1", "testbed/AcrobotHeight-v1"):
        env = gymnasium.make(env_id)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            check_env(env.unwrapped)
        assert not [w for w in caught if "infinity" in str(w.message)], env_id
        env.close()


def test_a_start_outside_the_rate_limits_is_refused():
    for env_id, start in (("testbed/Acrobot-v1", [0.0, 0.0, 13.0, 0.0]),
                          ("testbed/AcrobotHeight-v1", [0.0, 0.0, 0.0, -29.0])):
        env = gymnasium.make(env_id)
        with pytest.raises(ValueError, match="start rates must lie within"):
            env.reset(options={"start": start})
        env.close()
