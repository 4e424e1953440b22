"""Keepaway with one agent per keeper: the single-agent episodes, each keeper's rewards the
time between its own decisions."""

import numpy as np
import pytest

import testbed


def play(env, seed, action=0):
    observations, infos = env.reset(seed=seed)
    totals = {a: 0.0 for a in env.possible_agents}
    first = {}
    steps = 0
    while env.agents:
        (agent,) = observations  # only the keeper with the ball decides
        first.setdefault(agent, env._clock())
        observations, rewards, terminations, truncations, infos = env.step({agent: action})
        steps += 1
        for a, r in rewards.items():
            totals[a] += r
    return totals, first, steps, infos


def test_the_episodes_are_the_single_agent_ones_and_rewards_sum_per_keeper():
    agents = testbed.KeepawayAgents(keepers=4, takers=3)
    single = testbed.Keepaway(keepers=4, takers=3)
    for k in range(5):
        totals, first, steps, infos = play(agents, seed=9 if k == 0 else None)
        obs, _ = single.reset(seed=9 if k == 0 else None)
        n = 0
        while True:
            obs, _, terminated, truncated, info = single.step(0)
            n += 1
            if terminated or truncated:
                break
        assert steps == n
        end = info["simulated_s"]
        assert infos["keeper_0"]["simulated_s"] == end
        for agent, t0 in first.items():  # from its first decision to the end
            assert totals[agent] == pytest.approx(end - t0, abs=1e-9)
        for agent in set(agents.possible_agents) - set(first):
            assert totals[agent] == 0.0


def test_only_the_keeper_with_the_ball_may_act():
    env = testbed.KeepawayAgents()
    observations, _ = env.reset(seed=1)
    (agent,) = observations
    other = next(a for a in env.possible_agents if a != agent)
    with pytest.raises(ValueError, match=f"{agent} has the ball"):
        env.step({other: 0})
    with pytest.raises(ValueError, match="unknown agent 'keeper_9'"):
        env.action_space("keeper_9")
    assert env.observation_space(agent).shape == (13,)
    play(env, seed=1)
    with pytest.raises(ValueError, match="after the episode ended"):
        env.step({agent: 0})
