"""Types of the C++ extension (src/python/module.cpp); the Python classes around it are
the public API (testbed.Keepaway, testbed.vector.make, ...)."""

from typing import Any

import numpy as np
import numpy.typing as npt

__version__: str

class TestbedError(ValueError):
    """Bad input (a config key, a policy file): the message names the file and key."""

def evaluate(policy: Policy, task: str, options: dict[str, Any], where: str, episodes: int,
             seed: int, threads: int) -> list[dict[str, Any]]:
    """`episodes` (1 to 10^8) episodes of the policy on `task` from the random streams
    (seed, i), on `threads` (1 to 1024) threads: reward, decisions, simulated_s, success,
    end_cause, terminal_state for each."""

def train(args: list[str]) -> int:
    """`testbed train ARGS` in this process; the exit code."""

def tasks() -> list[dict[str, Any]]:
    """Every registered task: name, id, summary, options (config keys with defaults),
    start_sets ({name: (about, starts array)})."""

class TaskView:
    """What both environments show of their task: its config keys with the values used,
    and the shape of its observations and actions."""

    @property
    def observation_size(self) -> int: ...
    @property
    def observation_bounds(self) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """(low, high) of every observation variable; infinite where none holds."""
    @property
    def num_actions(self) -> int: ...
    @property
    def options(self) -> dict[str, Any]: ...

class Environment(TaskView):
    """One task's episodes; one call at a time (RuntimeError for a concurrent caller)."""

    def __init__(self, task: str, options: dict[str, Any], where: str,
                 record: bool = False, float32: bool = False) -> None: ...
    def render(self, width: int, height: int) -> npt.NDArray[np.uint8]:
        """The state now, (height, width, 3); sizes 16 to 8192 pixels a side."""
    @property
    def frame_rate(self) -> float:
        """Recorded frames per simulated second (0 without a recording)."""
    def reset(self, seed: int, index: int, start: list[float],
              drawn: bool = False) -> tuple[npt.NDArray[np.float64 | np.float32], bool]:
        """Episode `index` of `seed`; (observation, done before the first decision)."""
    def step(self, action: int) -> tuple[npt.NDArray[np.float64 | np.float32], float, bool, int]:
        """(observation, reward clock difference, done, the agent deciding next)."""
    def info(self) -> dict[str, Any]: ...
    def close(self) -> None: ...
    @property
    def closed(self) -> bool: ...
    @property
    def task_id(self) -> str: ...

class VectorEnvironment(TaskView):
    """N episodes of one task stepped together on threads, next-step autoreset; one call
    at a time (RuntimeError for a concurrent caller)."""

    def __init__(self, task: str, options: dict[str, Any], where: str, num_envs: int,
                 threads: int, truncation_causes: list[str]) -> None: ...
    def reset(self, seed: int, restart: bool) -> npt.NDArray[np.float64]: ...
    def step(self, actions: npt.ArrayLike) -> tuple[npt.NDArray[np.float64],
                                                    npt.NDArray[np.float64],
                                                    npt.NDArray[np.bool_],
                                                    npt.NDArray[np.bool_], dict[str, Any]]: ...
    def info(self) -> dict[str, Any]: ...
    def close(self) -> None: ...
    @property
    def closed(self) -> bool: ...
    @property
    def num_envs(self) -> int: ...

class Policy:
    """A policy file that `testbed train` wrote."""

    def __init__(self, path: str) -> None: ...
    def act(self, observation: npt.ArrayLike) -> int: ...
    def trace(self, observation: npt.ArrayLike) -> tuple[int, str]: ...
    @property
    def path(self) -> str: ...
    @property
    def task(self) -> str: ...
    @property
    def task_id(self) -> str: ...
    @property
    def algorithm(self) -> str: ...
    @property
    def observation_size(self) -> int: ...
    @property
    def num_actions(self) -> int: ...
