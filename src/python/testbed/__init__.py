"""testbed: the C++ simulators of the testbed from Python.

    import testbed
    env = testbed.Keepaway(keepers=4, takers=3, field=25)
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(0)

Every task of the task registry is an environment class (``testbed.ENVIRONMENTS``); with
Gymnasium importable they are ``gymnasium.Env`` subclasses registered as
``testbed/Keepaway-v2``, ``testbed/AcrobotHeight-v1`` and ``testbed/DoublePole-v1``;
``testbed/Acrobot-v1`` is Gymnasium's Acrobot-v1, step for step, in C++.
``testbed.KeepawayAgents`` is keepaway with one agent per keeper (PettingZoo's parallel API).
``testbed.vector.make(id, num_envs, threads=...)`` steps many in C++ across threads.
``testbed.load_policy(path)`` plays a policy file that ``testbed train`` wrote;
``testbed.train`` and ``testbed.evaluate`` do what the CLI does, in this process.
"""

from . import _testbed, vector
from .envs import (
    COMPATIBLE,
    ENVIRONMENTS,
    AcrobotHeight,
    AcrobotV1,
    DoublePole,
    Keepaway,
    TestbedEnv,
    gymnasium_id,
)
from .multiagent import KeepawayAgents
from .runs import evaluate, load_policy, resume, train

TestbedError = _testbed.TestbedError


def tasks():
    """Every registered task: name, versioned id, summary and config keys with defaults."""
    return _testbed.tasks()


def _register_with_gymnasium():
    try:
        import gymnasium
    except ImportError:
        return
    ids = {gymnasium_id(task): cls for task, cls in ENVIRONMENTS.items()}
    ids.update(COMPATIBLE)
    for env_id, cls in ids.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(
                id=env_id,
                entry_point=f"testbed.envs:{cls.__name__}",
                vector_entry_point=vector.entry_point(cls),
                # Gymnasium's own spec where the class is a drop-in (Acrobot-v1: 500, -100).
                max_episode_steps=cls.max_episode_steps,
                reward_threshold=cls.reward_threshold,
            )


_register_with_gymnasium()

__all__ = [
    "COMPATIBLE",
    "ENVIRONMENTS",
    "AcrobotHeight",
    "AcrobotV1",
    "DoublePole",
    "Keepaway",
    "KeepawayAgents",
    "TestbedEnv",
    "TestbedError",
    "evaluate",
    "gymnasium_id",
    "load_policy",
    "resume",
    "tasks",
    "train",
    "vector",
]
