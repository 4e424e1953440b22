"""Keepaway as several agents, in PettingZoo's parallel-API style: one agent per keeper.

    env = testbed.KeepawayAgents(keepers=3, takers=2)
    observations, infos = env.reset(seed=1)
    while env.agents:
        actions = {agent: policy(obs) for agent, obs in observations.items()}
        observations, rewards, terminations, truncations, infos = env.step(actions)

At each step only the keeper with the ball decides: ``observations`` holds that keeper's
state variables alone, and ``actions`` must name it (actions for the others are ignored,
as the framework's keepers without the ball play their hand-coded behaviour). Each keeper
is an independent learner as in the keepaway framework: its reward, given when it decides
again or when the episode ends, is the simulated time since its own previous decision, so
a keeper's rewards sum to the time from its first decision to the end. ``rewards`` holds
every keeper (0 for those not rewarded this step). The episodes are those of
``testbed.Keepaway`` and ``testbed keepaway eval`` for the same seed and index.
"""

from .envs import Keepaway, one_call_at_a_time


class KeepawayAgents:
    """One agent per keeper ("keeper_0", ...), numbered as the task numbers its keepers."""

    metadata = {"name": "testbed_keepaway_agents", "render_modes": []}

    def __init__(self, **options):
        self._env = Keepaway(**options)
        keepers = self._env.action_space.n  # K actions: hold, pass to the k-th nearest
        self.possible_agents = [f"keeper_{k}" for k in range(keepers)]
        self.agents = []
        self._last = {}
        self._pending = None

    def observation_space(self, agent):
        self._check(agent)
        return self._env.observation_space

    def action_space(self, agent):
        self._check(agent)
        return self._env.action_space

    def _check(self, agent):
        if agent not in self.possible_agents:
            allowed = ", ".join(self.possible_agents)
            raise ValueError(f"unknown agent {agent!r} (allowed: {allowed})")

    @one_call_at_a_time
    def reset(self, seed=None, options=None):
        obs, info = self._env.reset(seed=seed, options=options)
        self.agents = list(self.possible_agents)
        self._last = {}
        self._pending = self.possible_agents[info["agent"]]
        self._last[self._pending] = self._clock()
        infos = {a: dict(info) if a == self._pending else {} for a in self.agents}
        return {self._pending: obs}, infos

    @one_call_at_a_time
    def step(self, actions):
        if not self.agents:
            raise ValueError("step() after the episode ended; call reset()")
        if self._pending not in actions:
            raise ValueError(f"step(): {self._pending} has the ball and must act "
                             f"(got actions for {', '.join(actions) or 'nobody'})")
        obs, _, terminated, truncated, info = self._env.step(actions[self._pending])
        now = info["simulated_s"] if (terminated or truncated) else self._clock()
        rewards = {a: 0.0 for a in self.agents}
        if terminated or truncated:
            # Every keeper that decided gets the time from its last decision to the end.
            for agent, last in self._last.items():
                rewards[agent] = now - last
            terminations = {a: terminated for a in self.agents}
            truncations = {a: truncated for a in self.agents}
            infos = {a: dict(info) for a in self.agents}
            self.agents = []
            return {}, rewards, terminations, truncations, infos
        self._pending = self.possible_agents[info["agent"]]
        if self._pending in self._last:
            rewards[self._pending] = now - self._last[self._pending]
        self._last[self._pending] = now
        terminations = {a: False for a in self.agents}
        truncations = {a: False for a in self.agents}
        infos = {a: dict(info) if a == self._pending else {} for a in self.agents}
        return {self._pending: obs}, rewards, terminations, truncations, infos

    def _clock(self):
        # Simulated seconds so far: the reward clock counts 100 ms server cycles.
        return self._env._env.info()["clock"] * Keepaway.reward_scale

    @one_call_at_a_time
    def close(self):
        self._env.close()
