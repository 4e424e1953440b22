"""Vector environments: N episodes of one task stepped together in C++ across threads.

    envs = testbed.vector.make("testbed/Keepaway-v2", num_envs=64, threads=2)
    obs, info = envs.reset(seed=1)
    obs, rewards, terminated, truncated, info = envs.step(actions)

Gymnasium 1.x's next-step autoreset: the step after environment i's episode ended resets
it (its action is ignored; reward 0, not terminated, not truncated). After ``reset(seed=S)``
environment i plays episodes i, i + N, i + 2N, ... of seed S, which are those of
``testbed keepaway eval --seed S`` with the same indices, whatever ``threads`` is;
``reset()`` without a seed goes on to each environment's next episode.
"""

import threading

import numpy as np

from . import _testbed
from .envs import environment_class, one_call_at_a_time

try:
    import gymnasium
    from gymnasium.vector import AutoresetMode, VectorEnv as _Base
    from gymnasium.vector.utils import batch_space

    _spaces = gymnasium.spaces
except ImportError:
    gymnasium = None
    _Base = object
    from . import spaces as _spaces


class VectorEnv(_Base):
    """A vector of one registered task's environments (see the module's docstring)."""

    def __init__(self, env_class, num_envs, threads=1, **options):
        self._in_use = threading.Lock()  # one_call_at_a_time
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)):
            raise TypeError(f"num_envs {num_envs!r} must be an integer")
        if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)):
            raise TypeError(f"threads {threads!r} must be an integer")
        self.env_class = env_class
        where = f"testbed.vector.make({env_class.__name__})"
        self._env = _testbed.VectorEnvironment(
            env_class.task, env_class.config_of(options), where, int(num_envs), int(threads),
            sorted(env_class.truncation_causes),
        )
        self.num_envs = int(num_envs)
        d = self._env.observation_size
        self.single_observation_space = env_class._observation_space(self._env.observation_bounds)
        self.single_action_space = _spaces.Discrete(self._env.num_actions)
        if gymnasium is not None:
            self.observation_space = batch_space(self.single_observation_space, self.num_envs)
            self.action_space = batch_space(self.single_action_space, self.num_envs)
            self.metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP}
        else:
            single = self.single_observation_space
            self.observation_space = _spaces.Box(
                np.tile(single.low, (self.num_envs, 1)), np.tile(single.high, (self.num_envs, 1)),
                shape=(self.num_envs, d), dtype=single.dtype,
            )
            self.metadata = {"autoreset_mode": "NextStep"}
        self.render_mode = None
        self._seed = None

    @property
    def config(self):
        """Every config key of the task with the value these environments use."""
        return dict(self._env.options)

    @one_call_at_a_time
    def reset(self, *, seed=None, options=None):
        """With `seed` (an integer >= 0), environment i starts episode i of that seed; without,
        each goes on to its next episode (i + N, i + 2N, ...). No options. Returns the
        (num_envs, d) observations and info (``episode_index``, ``agent``, ``skipped``,
        ``seed``)."""
        if options:
            raise ValueError(f"reset(): options {sorted(options)} are not taken by a vector")
        restart = seed is not None or self._seed is None
        if seed is None:
            # Without a seed the environments go on to their next episodes; never seeded,
            # they start on one drawn from the OS.
            if self._seed is None:
                self._seed = int(np.random.SeedSequence().entropy % 2**63)
            seed = self._seed
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
            raise ValueError(f"reset(): seed {seed!r} must be a non-negative integer")
        self._seed = int(seed)
        obs = self._env.reset(self._seed, restart)
        info = self._env.info()
        info["seed"] = self._seed
        return self.env_class._observation(obs), info

    @one_call_at_a_time
    def step(self, actions):
        """One action per environment (num_envs integers in 0 .. n - 1); an environment whose
        episode ended at the last step is reset instead (next-step autoreset: its action
        ignored, reward 0, ``info["autoreset"]``). Returns (observations, rewards,
        terminated, truncated, info), arrays over the environments; rewards as the single
        environment's."""
        actions = np.asarray(actions)
        if actions.shape != (self.num_envs,) or not np.issubdtype(actions.dtype, np.integer):
            raise TypeError(
                f"step(): actions must be {self.num_envs} integers in "
                f"0..{self._env.num_actions - 1}, "
                f"not an array of shape {actions.shape} and dtype {actions.dtype}"
            )
        obs, clock, terminated, truncated, info = self._env.step(actions)
        obs = self.env_class._observation(obs)
        return obs, clock * self.env_class.reward_scale, terminated, truncated, info

    @one_call_at_a_time
    def close(self, **kwargs):
        """Frees the environments and the thread pool."""
        self._env.close()
        self.closed = True


def entry_point(env_class):
    """Gymnasium's ``vector_entry_point`` for `env_class`'s id: ``gymnasium.make_vec(id,
    num_envs, vectorization_mode="vector_entry_point", threads=..., **options)`` makes this
    module's VectorEnv. The spec's ``max_episode_steps`` is the class's own limit, which it
    passes; another is refused, as the vector cannot cut episodes elsewhere."""

    def create(num_envs, threads=1, max_episode_steps=None, **options):
        """`num_envs` (1 or more) environments on `threads` (1 to 1024) threads."""
        if max_episode_steps is not None and max_episode_steps != env_class.max_episode_steps:
            raise ValueError(
                f"max_episode_steps={max_episode_steps!r}: {env_class.__name__}'s episodes "
                f"end at {env_class.max_episode_steps!r} steps (set the task's own limit "
                "with its keyword arguments instead)"
            )
        return VectorEnv(env_class, num_envs, threads, **options)

    return create


def make(env_id, num_envs, threads=1, **options):
    """A vector of `num_envs` environments of `env_id` (a Gymnasium id such as
    testbed/Keepaway-v2, a task id or a task name), stepped on `threads` threads; the
    keyword arguments are the environment's."""
    return VectorEnv(environment_class(env_id), num_envs, threads, **options)
