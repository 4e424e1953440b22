"""testbed: the C++ simulators of the testbed from Python.

    import testbed
    env = testbed.Keepaway(keepers=4, takers=3, field=25)
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(0)

Every task of the task registry is an environment class (``testbed.ENVIRONMENTS``); with
Gymnasium importable they are ``gymnasium.Env`` subclasses registered as
``testbed/Keepaway-v2``, ``testbed/AcrobotHeight-v1`` and ``testbed/DoublePole-v1``.
``testbed.vector.make(id, num_envs, threads=...)`` steps many in C++ across threads.
``testbed.load_policy(path)`` plays a policy file that ``testbed train`` wrote;
``testbed.train`` and ``testbed.evaluate`` do what the CLI does, in this process.
"""

from . import _testbed, vector
from .envs import ENVIRONMENTS, AcrobotHeight, DoublePole, Keepaway, TestbedEnv, gymnasium_id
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
    for task in ENVIRONMENTS:
        env_id = gymnasium_id(task)
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=f"testbed.envs:{ENVIRONMENTS[task].__name__}")


_register_with_gymnasium()

__all__ = [
    "ENVIRONMENTS",
    "AcrobotHeight",
    "DoublePole",
    "Keepaway",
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
