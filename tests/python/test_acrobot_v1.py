"""testbed.AcrobotV1 against Gymnasium's own Acrobot-v1 (../shared/python, 1.3.0), from
the same states with the same actions: every transition's state within 1e-9 (the two
evaluate the same book equations in another order: rounding only), the same rewards,
terminations and truncations."""

import numpy as np
import pytest

import testbed

gymnasium = pytest.importorskip(
    "gymnasium", reason="Gymnasium is not importable (put ../shared/python on PYTHONPATH): "
    "the comparison needs its Acrobot-v1")


def test_every_transition_matches_gymnasium_within_1e_9():
    ours = testbed.AcrobotV1()
    for seed in range(3):
        theirs = gymnasium.make("Acrobot-v1")  # with its 500-step TimeLimit
        theirs.reset(seed=seed)
        rng = np.random.default_rng(seed)
        for t in range(500):
            state = np.array(theirs.unwrapped.state, dtype=np.float64)
            ours.reset(options={"start": list(state)})
            action = int(rng.integers(3))
            g_obs, g_reward, g_terminated, _, _ = theirs.step(action)
            o_obs, o_reward, o_terminated, _, _ = ours.step(action)
            assert np.max(np.abs(np.asarray(theirs.unwrapped.state) - ours.state)) < 1e-9
            assert o_obs.dtype == np.float32 and np.allclose(o_obs, g_obs, rtol=0, atol=1e-6)
            assert (o_reward, o_terminated) == (g_reward, g_terminated)
            if g_terminated:
                break


def test_a_whole_episode_follows_gymnasium_to_its_truncation():
    theirs = gymnasium.make("Acrobot-v1")
    theirs.reset(seed=7)
    ours = gymnasium.make("testbed/Acrobot-v1")
    ours.reset(options={"start": list(np.asarray(theirs.unwrapped.state, dtype=np.float64))})
    # Zero torque from near hanging never reaches the goal: both truncate at step 500.
    for t in range(500):
        g = theirs.step(1)
        o = ours.step(1)
        assert np.max(np.abs(np.asarray(theirs.unwrapped.state) - ours.unwrapped.state)) < 1e-9
        assert g[1:4] == o[1:4], t
    assert o[3] and not o[2]


def test_checker_spaces_and_the_vector():
    from gymnasium.utils.env_checker import check_env

    env = testbed.AcrobotV1()
    check_env(env, skip_render_check=True)
    assert env.observation_space == gymnasium.make("Acrobot-v1").observation_space
    assert env.action_space == gymnasium.make("Acrobot-v1").action_space
    envs = testbed.vector.make("testbed/Acrobot-v1", 4, threads=2)
    obs, _ = envs.reset(seed=1)
    assert obs.dtype == np.float32 and obs.shape == (4, 6)
    assert np.all(np.abs(obs[:, 4:]) <= 0.1)  # starts uniform in [-0.1, 0.1)
    with pytest.raises(TypeError, match="takes no keyword arguments"):
        testbed.AcrobotV1(engine="ode")


def test_it_renders_rgb_array_frames_as_gymnasiums_does():
    env = gymnasium.make("testbed/Acrobot-v1", render_mode="rgb_array")
    env.reset(seed=1)
    first = env.render()
    assert first.dtype == np.uint8 and first.ndim == 3 and first.shape[2] == 3
    for _ in range(5):
        env.step(2)
    assert (env.render() != first).any()  # the links moved
    assert env.metadata["render_fps"] == 5  # a step is 0.2 s
