"""Keepaway as several agents, in PettingZoo's parallel API: one agent per keeper.

    env = testbed.KeepawayAgents(keepers=3, takers=2)
    observations, infos = env.reset(seed=1)
    while env.agents:
        actions = {agent: policy(observations[agent]) for agent in env.agents}
        observations, rewards, terminations, truncations, infos = env.step(actions)

One step is one decision of the keeper with the ball, as in ``testbed.Keepaway``: every
keeper observes that decision's state variables (the holder's view, 4K + 2T - 3 numbers)
at every step, and ``infos[agent]["action_mask"]`` says whose action counts: all ones for
the holder, all zeros for the others, whose actions are ignored (they play their
hand-coded behaviour, as the framework's keepers without the ball do). Every keeper gets
the same reward, the simulated seconds since the previous step, so each keeper's return is
the episode's duration from its first decision: a team reward. (The single-agent
``Keepaway`` and the framework's independent learners reward a decision with the time to
the next decision of any keeper; summed over an episode the two agree.) The episodes are
those of ``testbed.Keepaway`` and ``testbed keepaway eval`` for the same seed and index.
"""

import threading
import warnings

import numpy as np

from .envs import Keepaway, one_call_at_a_time, spaces

try:  # PettingZoo is optional: with it, a pettingzoo.ParallelEnv.
    from pettingzoo import ParallelEnv as _Base
except ImportError:
    _Base = object

# The reset options this environment takes; PettingZoo's and Gymnasium's tests pass others,
# which it ignores with a warning as those APIs expect.
_RESET_OPTIONS = frozenset({"episode", "start"})


class KeepawayAgents(_Base):
    """One agent per keeper ("keeper_0", ...), numbered as the task numbers its keepers.

    Keyword arguments are ``testbed.Keepaway``'s (its config keys), and ``render_mode``
    ("rgb_array" or None)."""

    metadata = {"name": "testbed_keepaway_agents", "render_modes": ["rgb_array"],
                "is_parallelizable": True}

    def __init__(self, render_mode=None, **options):
        self._in_use = threading.Lock()  # one_call_at_a_time
        self._env = Keepaway(render_mode=render_mode, **options)
        self.render_mode = render_mode
        keepers = self._env.action_space.n  # K actions: hold, pass to the k-th nearest
        self.possible_agents = [f"keeper_{k}" for k in range(keepers)]
        self.agents = []
        # The same space objects every call, as PettingZoo's API test requires.
        self.observation_spaces = {a: self._env.observation_space for a in self.possible_agents}
        self.action_spaces = {a: self._env.action_space for a in self.possible_agents}
        # state(): 2K - 1 distances (m), as the end state of specs/sbb.md section 9.4.
        self.state_space = spaces.Box(0.0, np.inf, shape=(2 * keepers - 1,), dtype=np.float64)
        self._holder = None
        self._lead = 0.0  # the seconds before the episode's first decision
        self._observation = None

    @property
    def unwrapped(self):
        """This environment (it wraps nothing)."""
        return self

    @property
    def num_agents(self):
        """The keepers still playing (all of them during an episode, none after it)."""
        return len(self.agents)

    @property
    def max_num_agents(self):
        """K, the keepers."""
        return len(self.possible_agents)

    def observation_space(self, agent):
        """The agent's observation space: 4K + 2T - 3 state variables (m and rad, all >= 0)."""
        self._check(agent)
        return self.observation_spaces[agent]

    def action_space(self, agent):
        """The agent's actions: 0 holds, k passes to the k-th nearest teammate (K in all)."""
        self._check(agent)
        return self.action_spaces[agent]

    def _check(self, agent):
        if agent not in self.possible_agents:
            allowed = ", ".join(self.possible_agents)
            raise ValueError(f"unknown agent {agent!r} (allowed: {allowed})")

    @one_call_at_a_time
    def reset(self, seed=None, options=None):
        """Starts an episode (seed and options as ``testbed.Keepaway.reset``; other option
        keys are ignored with a warning). Returns every keeper's observation and info."""
        options = dict(options or {})
        ignored = sorted(set(options) - _RESET_OPTIONS)
        if ignored:
            warnings.warn(f"KeepawayAgents.reset(): options {ignored} ignored "
                          f"(it takes: {', '.join(sorted(_RESET_OPTIONS))})", stacklevel=3)
            for key in ignored:
                del options[key]
        obs, info = self._env.reset(seed=seed, options=options)
        self.agents = list(self.possible_agents)
        self._holder = self.possible_agents[info["agent"]]
        self._lead = self._clock()
        self._observation = obs
        return self._observations(), self._infos(info)

    @one_call_at_a_time
    def step(self, actions):
        """`actions` must hold the holder's (an integer in 0 .. K - 1); the others' are
        ignored. Returns observations, rewards (s since the previous step, the same for
        every keeper), terminations, truncations and infos, by agent."""
        if not self.agents:
            raise ValueError("step() after the episode ended; call reset()")
        if self._holder not in actions:
            raise ValueError(f"step(): {self._holder} has the ball and must act "
                             f"(got actions for {', '.join(actions) or 'nobody'})")
        obs, reward, terminated, truncated, info = self._env.step(actions[self._holder])
        # The single agent's reward is the time since its previous step, counted from the
        # episode's start: the team's counts from the first decision.
        reward, self._lead = reward - self._lead, 0.0
        rewards = {a: reward for a in self.agents}
        self._observation = obs
        terminations = {a: terminated for a in self.agents}
        truncations = {a: truncated for a in self.agents}
        if not (terminated or truncated):
            self._holder = self.possible_agents[info["agent"]]
        observations, infos = self._observations(), self._infos(info)
        if terminated or truncated:
            self.agents = []
        return observations, rewards, terminations, truncations, infos

    def _observations(self):
        return {a: self._observation for a in self.agents}

    def _infos(self, info):
        """Each keeper's: the step's info, its action mask, and who holds the ball."""
        n = self._env.action_space.n
        out = {}
        for a in self.agents:
            mask = np.ones(n, dtype=np.int8) if a == self._holder else np.zeros(n, dtype=np.int8)
            out[a] = dict(info, action_mask=mask, holder=self._holder)
        return out

    def _clock(self):
        # Simulated seconds so far: the reward clock counts 100 ms server cycles.
        return self._env._env.info()["clock"] * Keepaway.reward_scale

    def state(self):
        """A global view of the world now, without perception noise: the keepers' end-state
        distances of specs/sbb.md section 9.4 from the holder (m; what fitness sharing
        compares, and ``info["terminal_state"]`` at the end)."""
        if self._observation is None:
            raise ValueError("state() before reset()")
        return np.asarray(self._env._env.info()["terminal_state"], dtype=np.float64)

    def render(self):
        """The field now as a (height, width, 3) uint8 frame with render_mode="rgb_array";
        None without a render mode."""
        return self._env.render()

    @one_call_at_a_time
    def close(self):
        """Frees the episode."""
        self._env.close()
