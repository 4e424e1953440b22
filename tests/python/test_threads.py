"""Environments stepped from two threads: one call at a time, the second caller told so
by a RuntimeError, with no crash, hang or corrupted episode (the vector environment's C++
side releases the GIL while its episodes run)."""

import threading

import numpy as np
import pytest

import testbed

STEPS, REPEATS = 10000, 50


def hammer(call, steps, barrier, outcome):
    """`call()` `steps` times, counting the calls refused as in use."""
    ran = refused = 0
    barrier.wait()
    for _ in range(steps):
        try:
            call()
            ran += 1
        except RuntimeError as e:
            assert "is in use by another thread" in str(e), e
            refused += 1
    outcome.append((ran, refused))


def two_threads(call, steps=STEPS):
    barrier, outcome = threading.Barrier(2), []
    threads = [threading.Thread(target=hammer, args=(call, steps, barrier, outcome))
               for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=120)
        assert not t.is_alive(), "a thread hung"
    assert len(outcome) == 2  # neither thread died of another exception
    return outcome


@pytest.mark.parametrize("env_id", ["testbed/Keepaway-v2", "testbed/Acrobot-v1"])
def test_a_vector_environment_takes_one_call_at_a_time(env_id):
    refused = 0
    for repeat in range(REPEATS):
        envs = testbed.vector.make(env_id, 2, threads=1)
        envs.reset(seed=repeat)
        actions = np.zeros(2, dtype=np.int64)
        # Every other repeat through the C++ object itself, whose own guard then answers.
        step = envs.step if repeat % 2 == 0 else envs._env.step
        outcome = two_threads(lambda: step(actions))
        assert sum(r + f for r, f in outcome) == 2 * STEPS
        refused += sum(f for _, f in outcome)
        # Still whole: it steps on, and its episodes are its own (environment i plays
        # episodes i, i + 2, ...).
        _, _, _, _, info = envs.step(actions)
        assert all(int(k) % 2 == i for i, k in enumerate(info["episode_index"]))
        envs.close()
    # The guard was met, not dodged: the threads did overlap.
    assert refused > 0


def test_a_single_environment_takes_one_call_at_a_time():
    env = testbed.Keepaway()
    env.reset(seed=1)

    def step():
        _, _, terminated, truncated, _ = env.step(0)
        if terminated or truncated:
            env.reset()

    outcome = two_threads(step, steps=2000)
    assert sum(r + f for r, f in outcome) == 4000
    _, info = env.reset(seed=1)
    assert info["episode_index"] == 0
    env.close()
