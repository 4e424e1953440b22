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

import sys as _sys

try:
    from . import _testbed
except ImportError as _error:  # built for another interpreter? Say which, not "partially initialized"
    from ._build_info import EXECUTABLE as _BUILT_WITH
    from ._build_info import PYTHON as _BUILT_FOR

    _running = "%d.%d.%d" % _sys.version_info[:3]
    if _BUILT_FOR.split(".")[:2] == _running.split(".")[:2]:
        raise
    raise ImportError(
        f"testbed's C++ module was built for Python {_BUILT_FOR} ({_BUILT_WITH}); this is "
        f"Python {_running} ({_sys.executable}). Run it with {_BUILT_WITH}, or build it for "
        "this interpreter (pip install --no-build-isolation . with it)"
    ) from _error

from . import vector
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
__version__ = _testbed.__version__  # CMakeLists.txt's project version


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
    "__version__",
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
