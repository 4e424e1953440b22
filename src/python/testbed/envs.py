"""Gymnasium environments over the testbed's C++ tasks.

One class per task of the task registry; the C++ side (``_testbed.Environment``) is the
task seam itself, so an environment plays exactly the episodes ``testbed`` plays: after
``reset(seed=S)`` the k-th episode (k = 0, 1, ...) is episode k of ``testbed keepaway
eval --seed S`` (the random stream (S, k)); a keepaway episode that ends before its first
decision is skipped (its index is in ``info["skipped"]``), so then the episode played is the
next one. ``options={"episode": k}`` jumps to episode
k of the current seed; ``options={"start": [...]}`` starts from the task's start-state
vector (the acrobot's theta1, theta2, dtheta1, dtheta2), and ``options={"start":
("generalisation", i)}`` from start i of one of the task's named start sets
(``start_sets()``: the acrobot's 100 generalisation starts, the double pole's 625);
``options={"start": "drawn"}`` draws one as training draws its random starts (the
acrobot's point population: theta1 uniform on the circle, at rest), from the stream
(seed, k, 1).

Keyword arguments are the task's config keys without their prefix (``length=25`` is
``keepaway.length = 25``; ``testbed tasks`` lists them with their defaults).
"""

import functools
import secrets
import threading

import numpy as np

from . import _testbed

try:
    import gymnasium
    from gymnasium import spaces

    _Base = gymnasium.Env
except ImportError:  # Gymnasium is optional: numpy-only spaces, no registration.
    gymnasium = None
    from . import spaces

    _Base = object

_TASKS = {t["name"]: t for t in _testbed.tasks()}


def in_use_error(obj):
    """What a second concurrent caller of `obj` gets."""
    return RuntimeError(
        f"this {type(obj).__name__} is in use by another thread (it takes one call at a time)"
    )


def one_call_at_a_time(method):
    """Refuses a second concurrent caller of the object with a RuntimeError: an environment
    takes one call at a time (its C++ side releases the GIL while episodes run, and its
    Python side keeps the episode's count), so a second thread is told, never let in. The
    object's __init__ makes its `_in_use` lock (about 0.2 us a call)."""

    @functools.wraps(method)
    def guarded(self, *args, **kwargs):
        lock = self._in_use
        if not lock.acquire(False):
            raise in_use_error(self)
        try:
            return method(self, *args, **kwargs)
        finally:
            lock.release()

    return guarded


def _seed_draw(np_random):
    """A 63-bit episode seed drawn from Gymnasium's generator (or the OS without it)."""
    if np_random is None:
        return secrets.randbits(63)
    return int(np_random.integers(0, 2**63 - 1))


class TestbedEnv(_Base):
    """The Gymnasium API over one registered task; subclasses name the task."""

    task = None  # the registry's name, set by each subclass
    # End causes that are a time limit (Gymnasium's truncation), not the task's end.
    truncation_causes = frozenset({"limit"})
    # The reward of a step is the task's reward clock's difference times this.
    reward_scale = 1.0
    # Keyword arguments that set several keys, {name: (key, key, ...)}.
    aliases = {}
    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}
    # The frame render() draws, (width, height) in pixels.
    render_size = (640, 480)
    # The Gymnasium spec's, where there is one to match (AcrobotV1): an episode's length
    # in steps, and the return that counts as solved. The tasks' own limits are their
    # config keys.
    max_episode_steps = None
    reward_threshold = None
    # The observations' type; the bounds come from the task (C++ observation_bounds).
    observation_dtype = np.float64

    def __init__(self, render_mode=None, **options):
        self._in_use = threading.Lock()  # one_call_at_a_time
        modes = type(self).metadata["render_modes"]
        if render_mode is not None and render_mode not in modes:
            raise ValueError(
                f"render_mode={render_mode!r} (allowed: None, {', '.join(map(repr, modes))})"
            )
        self.render_mode = render_mode
        name = type(self).__name__
        config = self.config_of(options)
        self._env = _testbed.Environment(
            self.task, config, f"testbed.{name}", record=render_mode == "rgb_array",
            float32=self.observation_dtype == np.float32,
        )
        self._fps_known = render_mode != "rgb_array"
        self.observation_space = self._observation_space(self._env.observation_bounds)
        self.action_space = spaces.Discrete(self._env.num_actions)
        self._num_actions = self._env.num_actions
        self._seed = None
        self._index = 0
        self._decisions = 0

    @classmethod
    def _observation_space(cls, bounds):
        """A Box from the task's (low, high) bounds (infinite where none holds)."""
        low, high = (np.asarray(b, dtype=cls.observation_dtype) for b in bounds)
        return spaces.Box(low, high, shape=low.shape, dtype=cls.observation_dtype)

    @staticmethod
    def _observation(obs):
        # The vector's observations as the single environment's (which C++ makes in the
        # observation space's dtype).
        return obs

    @classmethod
    def config_of(cls, options):
        """The task's config keys the keyword arguments set: {"keepaway.length": 25, ...}."""
        defaults = _TASKS[cls.task]["options"]
        prefix = cls.task + "."
        allowed = sorted([k[len(prefix):] for k in defaults] + list(cls.aliases))
        config = {}
        for key, value in options.items():
            if key in cls.aliases:
                for full in cls.aliases[key]:
                    config[full] = value
            elif prefix + key in defaults:
                config[prefix + key] = value
            else:
                raise TypeError(
                    f"{cls.__name__}() got an unexpected keyword argument {key!r} "
                    f"(allowed: {', '.join(allowed)})"
                )
        return config

    @classmethod
    def start_sets(cls):
        """The task's named start sets: {name: (about, array of start vectors)}."""
        return dict(_TASKS[cls.task]["start_sets"])

    def _start_vector(self, start):
        if isinstance(start, tuple) and len(start) == 2 and isinstance(start[0], str):
            name, i = start
            sets = self.start_sets()
            if name not in sets:
                allowed = ", ".join(sets) or "none"
                raise ValueError(f"reset(): no start set {name!r} (allowed: {allowed})")
            starts = sets[name][1]
            whole = isinstance(i, (int, np.integer)) and not isinstance(i, bool)
            if not whole or not 0 <= i < len(starts):
                raise ValueError(
                    f"reset(): start {i!r} of {name!r} (allowed: 0 to {len(starts) - 1})"
                )
            return [float(x) for x in starts[i]]
        forms = "'drawn', a (start set, index) pair, or a list of the start state's numbers"
        if isinstance(start, (str, bytes, dict)):
            raise ValueError(f"reset(): start {start!r} is not a start (allowed: {forms})")
        try:
            return [float(x) for x in start]
        except (TypeError, ValueError):
            raise ValueError(
                f"reset(): start {start!r} is not a start (allowed: {forms})"
            ) from None

    @property
    def task_id(self):
        """The versioned task id (``keepaway-v2``), as policy files record it."""
        return self._env.task_id

    @property
    def config(self):
        """Every config key of the task with the value this environment uses."""
        return dict(self._env.options)

    @one_call_at_a_time
    def reset(self, *, seed=None, options=None):
        """Starts the next episode: with `seed` (an integer >= 0) episode 0 of that seed, else
        the current seed's next (a seed drawn from ``np_random`` if never seeded).
        ``options``: ``episode`` (an index >= 0 of the current seed) and ``start`` ('drawn',
        a (start set, index) pair, or the task's start-state numbers). Returns (observation,
        info): info holds ``seed``, ``episode_index``, ``skipped`` (episodes over before
        their first decision), ``agent`` and ``decisions`` (0)."""
        options = dict(options or {})
        unknown = set(options) - {"episode", "start"}
        if unknown:
            raise ValueError(
                f"reset(): unknown options {sorted(unknown)} (allowed: episode, start)"
            )
        if seed is not None:
            if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
                raise ValueError(f"reset(): seed {seed!r} must be a non-negative integer")
        if _Base is not object:
            super().reset(seed=seed)  # seeds np_random as Gymnasium does
        if seed is not None:
            self._seed, self._index = int(seed), 0
        elif self._seed is None:  # never seeded: a seed drawn at random
            generator = self.np_random if _Base is not object else None
            self._seed, self._index = _seed_draw(generator), 0
        if "episode" in options:
            index = options["episode"]
            if not isinstance(index, (int, np.integer)) or index < 0:
                raise ValueError(f"reset(): episode {index!r} must be a non-negative integer")
            self._index = int(index)
        drawn = options.get("start") == "drawn"
        start = [] if drawn else self._start_vector(options.get("start", []))
        skipped = []
        while True:
            obs, done = self._env.reset(self._seed, self._index, start, drawn)
            self._index += 1
            if not done:
                break
            # Over before its first decision (a keepaway taker can reach the ball first):
            # nothing to decide, so the learner never sees it, as in the keepaway framework.
            skipped.append(self._index - 1)
        info = {"seed": self._seed, "episode_index": self._index - 1, "skipped": skipped}
        self._decisions = 0
        if not self._fps_known:
            # The recorded frames' rate, which the configuration sets (the acrobot's case).
            self.metadata = dict(type(self).metadata, render_fps=self._env.frame_rate)
            self._fps_known = True
        info["agent"] = self._env.info()["agent"]
        info["decisions"] = 0
        return obs, info

    def _action(self, action):
        """`action` as an int in range, or the TypeError / ValueError that says why not."""
        n = self._num_actions
        if isinstance(action, (bool, np.bool_)) or not isinstance(action, (int, np.integer)):
            if not (isinstance(action, np.ndarray) and action.shape == ()
                    and np.issubdtype(action.dtype, np.integer)):
                raise TypeError(f"step(): action {action!r} must be an integer in 0..{n - 1}")
        action = int(action)
        if not 0 <= action < n:  # before pybind11's 64-bit conversion
            raise ValueError(f"step(): action {action} is out of range (allowed: 0 to {n - 1})")
        return action

    def step(self, action):
        """Applies `action` (an integer in 0 .. action_space.n - 1) until the next decision.
        Returns (observation, reward, terminated, truncated, info): the reward is the task's
        reward clock's difference (keepaway: seconds; the acrobot: -1 a decision; the double
        pole: +1 a decision) times ``reward_scale``; info holds ``agent`` and ``decisions``,
        and on the last step ``end_cause``, ``simulated_s`` (s), ``episode_reward`` and
        ``terminal_state``."""
        # The hot path: one_call_at_a_time's guard written in, and a plain int in range
        # checked without the calls _action makes for the other kinds.
        if not self._in_use.acquire(False):
            raise in_use_error(self)
        try:
            if type(action) is not int or not 0 <= action < self._num_actions:
                action = self._action(action)
            obs, clock, done, agent = self._env.step(action)
            self._decisions += 1
            info = {"agent": agent, "decisions": self._decisions}
            terminated = truncated = False
            if done:
                info.update(self._env.info())  # end cause, end state, the task's own score
                truncated = info["end_cause"] in self.truncation_causes
                terminated = not truncated
            return obs, clock * self.reward_scale, terminated, truncated, info
        finally:
            self._in_use.release()

    @one_call_at_a_time
    def render(self):
        """With render_mode="rgb_array", the state the episode shows now as a (height,
        width, 3) uint8 frame, drawn by the task's scene as ``testbed render`` draws it (the
        OSMesa renderer); None without a render mode, as Gymnasium's environments."""
        if self.render_mode is None:
            return None
        width, height = self.render_size
        return self._env.render(int(width), int(height))

    @one_call_at_a_time
    def close(self):
        """Frees the episode; any later call but close raises ValueError."""
        self._env.close()


class Keepaway(TestbedEnv):
    """Keepaway's SMDP view: the keeper with the ball decides (hold, or pass to the k-th
    nearest teammate) from the 4K+2T-3 state variables; the reward is the simulated
    seconds until the next decision of any keeper or the end, so an episode's rewards sum
    to its duration. ``info["agent"]`` is the keeper that decides next; the last step's
    info holds the end cause and the end-state variables. The observation space bounds
    the distances (m) below by 0 and the angles (rad) to [0, pi]; no upper bound on a
    distance holds for every field, noise and wandering player."""

    task = "keepaway"
    reward_scale = 0.1  # the reward clock counts server cycles of 100 ms (rcssserver)
    aliases = {"field": ("keepaway.length", "keepaway.width")}


class AcrobotHeight(TestbedEnv):
    """The acrobot height task (Case 1 or 2, ODE or RK4): torque -1, 0, +1; reward -1 a
    decision until the tip is above the goal height (terminated) or the decision cap
    (truncated). Observations are (theta1, theta2) in [-pi, pi] rad and (dtheta1, dtheta2)
    within the saturation limits, 4 pi and 9 pi rad/s (unbounded with
    ``velocity_limits=False``); a start outside those limits is refused."""

    task = "acrobot"
    metadata = {"render_modes": ["rgb_array"], "render_fps": 5}


class DoublePole(TestbedEnv):
    """Double-pole balancing (with or without velocities): push left or right; reward +1
    a decision balanced; the poles falling or the cart leaving the track terminates,
    balancing max_decisions truncates. The observation space is unbounded: the terminal
    observation lies past the track's end or the failure angle by one decision's motion."""

    task = "doublepole"
    metadata = {"render_modes": ["rgb_array"], "render_fps": 50}
    truncation_causes = frozenset({"balanced"})


class AcrobotV1(TestbedEnv):
    """Gymnasium's Acrobot-v1, step for step (src/python/acrobot_v1.hpp): the same
    observation (float32 cos/sin of the angles and the rates), reward (-1 a step, 0 on the
    step that reaches the goal), termination and truncation (500 steps), so that code
    written for it can swap this in. Its starts are drawn from our random streams, so
    ``reset(seed=S)`` starts elsewhere than Gymnasium's; ``options={"start": state}`` takes
    any (theta1, theta2, dtheta1, dtheta2) with |dtheta1| <= 4 pi and |dtheta2| <= 9 pi
    rad/s, the observation space's bounds."""

    task = "acrobot-v1"
    # rgb_array: the acrobot's scene; a step is 0.2 s (Gymnasium's own says 15 fps).
    metadata = {"render_modes": ["rgb_array"], "render_fps": 5}
    max_episode_steps = 500  # Gymnasium's Acrobot-v1, which it also truncates at
    reward_threshold = -100.0
    observation_dtype = np.float32

    @staticmethod
    def _observation(obs):
        return obs.astype(np.float32)

    @classmethod
    def config_of(cls, options):
        """Acrobot-v1 has Gymnasium's rules and no config keys: {} for no keyword arguments."""
        if options:
            raise TypeError(f"AcrobotV1() takes no keyword arguments (got {', '.join(options)})")
        return {}

    @classmethod
    def start_sets(cls):
        """Acrobot-v1 has no named start sets: {}."""
        return {}

    @property
    def state(self):
        """(theta1, theta2, dtheta1, dtheta2), as Gymnasium's ``env.unwrapped.state``."""
        return self._env.info()["terminal_state"]


# Each registered task's environment class, by the registry's name.
ENVIRONMENTS = {cls.task: cls for cls in (Keepaway, AcrobotHeight, DoublePole)}
# Environments of other rules than a registered task's, by Gymnasium id.
COMPATIBLE = {"testbed/Acrobot-v1": AcrobotV1}


def gymnasium_id(task):
    """testbed/Keepaway-v2 for keepaway-v2: the class name with the task's version."""
    version = _TASKS[task]["id"].rsplit("-v", 1)[1]
    return f"testbed/{ENVIRONMENTS[task].__name__}-v{version}"


def environment_class(env_id):
    """The class an id names: a Gymnasium id (testbed/Keepaway-v2), a task id
    (keepaway-v2) or a task name (keepaway). Another version is a ValueError."""
    for task, cls in ENVIRONMENTS.items():
        if env_id in (task, _TASKS[task]["id"], gymnasium_id(task)):
            return cls
    for gym_id, cls in COMPATIBLE.items():
        if env_id in (gym_id, cls.task):
            return cls
    known = [f"{gymnasium_id(t)} / {_TASKS[t]['id']} / {t}" for t in ENVIRONMENTS]
    known += list(COMPATIBLE)
    raise ValueError(f"unknown environment id {env_id!r} (allowed: {'; '.join(known)})")
