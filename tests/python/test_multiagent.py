"""Keepaway with one agent per keeper: PettingZoo's parallel API (its own API test, from
../shared/python), the single-agent episodes, every keeper observing every decision, the
action mask saying whose action counts, and the team reward."""

import warnings

import numpy as np
import pytest

import testbed


def play(env, seed, action=0):
    observations, infos = env.reset(seed=seed)
    totals = {a: 0.0 for a in env.possible_agents}
    start = env._clock()
    steps = 0
    while env.agents:
        assert set(observations) == set(env.agents) == set(infos)
        (holder,) = [a for a in env.agents if infos[a]["action_mask"].all()]
        assert all(not infos[a]["action_mask"].any() for a in env.agents if a != holder)
        first = observations[holder]
        assert all(np.array_equal(observations[a], first) for a in env.agents)
        actions = {a: action for a in env.agents}
        observations, rewards, terminations, truncations, infos = env.step(actions)
        steps += 1
        assert len(set(rewards.values())) == 1  # one team reward
        for a, r in rewards.items():
            totals[a] += r
    return totals, start, steps, infos


def test_the_episodes_are_the_single_agent_ones_and_every_keeper_gets_the_team_reward():
    agents = testbed.KeepawayAgents(keepers=4, takers=3)
    single = testbed.Keepaway(keepers=4, takers=3)
    for k in range(5):
        totals, start, steps, infos = play(agents, seed=9 if k == 0 else None)
        single.reset(seed=9 if k == 0 else None)
        n, single_total = 0, 0.0
        while True:
            _, reward, terminated, truncated, info = single.step(0)
            n, single_total = n + 1, single_total + reward
            if terminated or truncated:
                break
        assert steps == n
        end = info["simulated_s"]
        assert infos["keeper_0"]["simulated_s"] == end
        for agent in agents.possible_agents:  # the duration from the first decision
            assert totals[agent] == pytest.approx(end - start, abs=1e-9)
        # The single agent's rewards count from the episode's start, before the first
        # decision too: the two differ by that lead.
        assert single_total == pytest.approx(end, abs=1e-9)


def test_only_the_keeper_with_the_ball_must_act():
    env = testbed.KeepawayAgents()
    _, infos = env.reset(seed=1)
    holder = infos["keeper_0"]["holder"]
    other = next(a for a in env.possible_agents if a != holder)
    with pytest.raises(ValueError, match=f"{holder} has the ball"):
        env.step({other: 0})
    with pytest.raises(ValueError, match="unknown agent 'keeper_9'"):
        env.action_space("keeper_9")
    assert env.observation_space(holder).shape == (13,)
    assert env.observation_spaces[holder] is env.observation_space(holder)
    assert env.num_agents == env.max_num_agents == 3
    assert env.state().shape == env.state_space.shape == (5,)
    play(env, seed=1)
    assert env.num_agents == 0
    with pytest.raises(ValueError, match="after the episode ended"):
        env.step({holder: 0})


def test_unknown_reset_options_are_ignored_with_a_warning():
    env = testbed.KeepawayAgents()
    with pytest.warns(UserWarning, match=r"options \['options'\] ignored"):
        observations, _ = env.reset(seed=0, options={"options": 1})
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        again, _ = env.reset(seed=0, options={"episode": 0})
    assert all(np.array_equal(observations[a], again[a]) for a in env.agents)


def test_it_renders_the_field():
    env = testbed.KeepawayAgents(render_mode="rgb_array")
    env.reset(seed=2)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert testbed.KeepawayAgents().render() is None


def test_pettingzoos_parallel_api_test_passes():
    parallel_test = pytest.importorskip(
        "pettingzoo.test", reason="PettingZoo is not importable (put ../shared/python on "
        "PYTHONPATH)")
    with warnings.catch_warnings():
        # Its own checks warn of what does not conform (a live agent without an
        # observation, ...): each is an error here. Its reset passes an unknown option,
        # which the environment ignores with a warning of its own, as PettingZoo expects.
        warnings.simplefilter("error", UserWarning)
        warnings.filterwarnings("ignore", message=r"KeepawayAgents\.reset\(\): options")
        parallel_test.parallel_api_test(testbed.KeepawayAgents(keepers=4, takers=3),
                                        num_cycles=500)
