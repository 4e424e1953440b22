"""Vector environments: the episodes of keepaway eval by index, whatever the thread
count, with Gymnasium 1.x's next-step autoreset."""

import json
import os
import subprocess
import tempfile

import numpy as np
import pytest

import testbed

BINARY = os.environ.get("TESTBED_BINARY", "build/testbed")


def eval_episodes(n, seed):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "episodes.jsonl")
        subprocess.run([BINARY, "keepaway", "eval", "--policy", "always-hold", "--episodes",
                        str(n), "--seed", str(seed), "--episodes-out", path],
                       check=True, capture_output=True)
        with open(path) as f:
            return {e["episode"]: e for e in map(json.loads, f)}


def test_environment_i_plays_episodes_i_plus_multiples_of_n_as_keepaway_eval_does():
    n, seed = 4, 11
    cli = eval_episodes(40, seed)
    envs = testbed.vector.make("keepaway-v2", n, threads=2)
    _, info = envs.reset(seed=seed)
    assert list(info["episode_index"]) == [0, 1, 2, 3]
    ended, returns = {}, np.zeros(n)
    while len(ended) < 12:
        obs, rewards, terminated, truncated, info = envs.step(np.zeros(n, dtype=np.int64))
        returns += rewards
        for i in np.flatnonzero(terminated | truncated):
            k = int(info["episode_index"][i])
            assert k % n == i  # environment i plays episodes i, i + n, ...
            ended[k] = (info["end_cause"][i], int(info["decisions"][i]), info["simulated_s"][i],
                        returns[i])
            returns[i] = 0.0
    for k, (cause, decisions, seconds, total) in ended.items():
        if k >= 40:
            continue
        assert (cause, decisions, seconds) == (
            cli[k]["end_cause"], cli[k]["decisions"], cli[k]["duration_s"])
        assert total == pytest.approx(seconds, rel=1e-12)  # rewards sum to the duration


def play(threads, steps=300):
    envs = testbed.vector.make("testbed/Keepaway-v2", 7, threads=threads, keepers=4, takers=3)
    obs, _ = envs.reset(seed=5)
    rng = np.random.default_rng(0)
    trace = [obs]
    for _ in range(steps):
        obs, rewards, terminated, truncated, info = envs.step(rng.integers(0, 4, size=7))
        trace += [obs, rewards, terminated, truncated, info["episode_index"]]
    envs.close()
    return trace


def test_results_do_not_depend_on_the_thread_count():
    one, three = play(1), play(3)
    assert all(np.array_equal(a, b) for a, b in zip(one, three))


def test_the_step_after_an_episode_ends_resets_that_environment_only():
    envs = testbed.vector.make("doublepole", 2, max_decisions=3)
    envs.reset(seed=0)
    for _ in range(3):
        _, rewards, terminated, truncated, info = envs.step(np.array([0, 1]))
    assert list(truncated) == [True, True] and not terminated.any()
    obs, rewards, terminated, truncated, info = envs.step(np.array([5, 5]))  # ignored
    assert list(info["autoreset"]) == [True, True] and list(rewards) == [0.0, 0.0]
    assert not (terminated | truncated).any() and list(info["episode_index"]) == [2, 3]
    # reset() without a seed goes on to each environment's next episode; with one, restarts.
    _, info = envs.reset()
    assert list(info["episode_index"]) == [4, 5]
    _, info = envs.reset(seed=0)
    assert list(info["episode_index"]) == [0, 1]


def test_a_vector_is_a_gymnasium_vector_env_and_rejects_bad_input():
    gymnasium = pytest.importorskip("gymnasium", reason="Gymnasium is not importable")
    envs = testbed.vector.make("testbed/AcrobotHeight-v1", 3, engine="rk4")
    assert isinstance(envs, gymnasium.vector.VectorEnv)
    assert envs.observation_space.shape == (3, 4) and envs.single_action_space.n == 3
    with pytest.raises(ValueError, match="before reset"):
        envs.step(np.zeros(3, dtype=int))
    envs.reset(seed=1)
    with pytest.raises(ValueError, match="environment 1 is out of range"):
        envs.step(np.array([0, 3, 0]))
    with pytest.raises(TypeError, match="3 integers"):
        envs.step(np.zeros(2, dtype=int))
    with pytest.raises(TypeError, match="unexpected keyword argument 'engin'"):
        testbed.vector.make("acrobot", 2, engin="rk4")
    with pytest.raises(ValueError, match="unknown environment id 'testbed/Acrobot-v9'"):
        testbed.vector.make("testbed/Acrobot-v9", 2)
    with pytest.raises(ValueError, match="num_envs 0"):
        testbed.vector.make("acrobot", 0)
    envs.close()
    with pytest.raises(ValueError, match="closed"):
        envs.reset(seed=1)
