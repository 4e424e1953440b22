"""The Python environments: Gymnasium's API and checker, the CLI's episodes step for step,
and bad input as Python exceptions. Run by ctest (python.envs) with build/python and
../shared/python (Gymnasium 1.3.0) on PYTHONPATH; TESTBED_BINARY is the testbed executable."""

import json
import os
import subprocess
import tempfile

import numpy as np
import pytest

import testbed

BINARY = os.environ.get("TESTBED_BINARY", "build/testbed")


def gymnasium_or_skip():
    return pytest.importorskip(
        "gymnasium",
        reason="Gymnasium is not importable (put ../shared/python on PYTHONPATH, or pip "
        "install gymnasium): the checker tests need it",
    )


def run_cli(*args):
    out = subprocess.run([BINARY, *args], check=True, capture_output=True, text=True)
    return out.stdout


def test_every_registered_task_has_an_environment_and_a_gymnasium_id():
    assert sorted(testbed.ENVIRONMENTS) == sorted(t["name"] for t in testbed.tasks())
    ids = {testbed.gymnasium_id(t) for t in testbed.ENVIRONMENTS}
    assert ids == {"testbed/Keepaway-v2", "testbed/AcrobotHeight-v1", "testbed/DoublePole-v1"}


@pytest.mark.parametrize("task", sorted(testbed.ENVIRONMENTS))
def test_gymnasium_checker_passes(task):
    gymnasium = gymnasium_or_skip()
    from gymnasium.utils.env_checker import check_env

    env = gymnasium.make(testbed.gymnasium_id(task), render_mode="rgb_array")
    assert isinstance(env.unwrapped, gymnasium.Env)
    # An open side of a Box warns (Keepaway, DoublePole); every other finding is an error.
    check_env(env.unwrapped)
    env.close()


@pytest.mark.parametrize("task", sorted(testbed.ENVIRONMENTS))
def test_rgb_array_frames_show_the_state_now(task):
    env = testbed.ENVIRONMENTS[task](render_mode="rgb_array")
    env.render_size = (160, 120)
    env.reset(seed=1)
    first = env.render()
    assert first.shape == (120, 160, 3) and first.dtype == np.uint8
    assert first.std() > 0  # a drawn scene, not a blank frame
    for _ in range(3):
        env.step(0)
    # The bodies moved: the frame after three steps differs from the first.
    assert (env.render() != first).any()
    assert env.metadata["render_fps"] > 0
    assert testbed.ENVIRONMENTS[task]().render() is None
    with pytest.raises(ValueError, match="render_mode='human'"):
        testbed.ENVIRONMENTS[task](render_mode="human")


def always_hold_episode(env, seed=None, episode=None):
    options = {} if episode is None else {"episode": episode}
    obs, info = env.reset(seed=seed, options=options)
    total, steps = 0.0, 0
    while True:
        obs, reward, terminated, truncated, info = env.step(0)
        total += reward
        steps += 1
        assert obs.shape == env.observation_space.shape and obs.dtype == np.float64
        if terminated or truncated:
            return total, steps, terminated, info


def test_keepaway_episodes_are_those_of_keepaway_eval_with_the_same_seed():
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "episodes.jsonl")
        run_cli("keepaway", "eval", "--policy", "always-hold", "--episodes", "4", "--seed", "7",
                "--field", "25", "--episodes-out", path)
        with open(path) as f:
            cli = [json.loads(line) for line in f]
    env = testbed.Keepaway(field=25)
    # An episode over before its first decision has nothing to step through: reset skips it.
    played = [e for e in cli if e["decisions"] > 0]
    for k, expected in enumerate(played):
        # The first reset takes the seed; each later reset plays the next episode.
        total, steps, terminated, info = always_hold_episode(env, seed=7 if k == 0 else None)
        assert info["end_cause"] == expected["end_cause"]
        assert steps == expected["decisions"] == info["decisions"]
        assert info["simulated_s"] == expected["duration_s"]
        # The end state is bit for bit the CLI's (JSON keeps 17 significant digits).
        assert list(info["terminal_state"]) == expected["end_state"]
        # Rewards are seconds to the next decision: they sum to the duration (the sum
        # of 0.1 s steps rounds, a few ulps of 10 s).
        assert total == pytest.approx(expected["duration_s"], rel=1e-12)
        assert terminated == (expected["end_cause"] != "limit")
    # options["episode"] replays any episode of the current seed.
    _, steps, _, info = always_hold_episode(env, episode=played[-1]["episode"])
    assert steps == played[-1]["decisions"] and info["simulated_s"] == played[-1]["duration_s"]


def test_acrobot_episode_is_that_of_acrobot_run():
    cli = json.loads(run_cli("acrobot", "run", "--engine", "rk4", "--policy", "pump", "--json"))
    env = testbed.AcrobotHeight(engine="rk4")
    obs, _ = env.reset(seed=1)
    steps, total = 0, 0.0
    while True:
        # The pump baseline: tau = -sign(dtheta1) (sims/acrobot/baselines.cpp).
        obs, reward, terminated, truncated, info = env.step(2 if obs[2] < 0.0 else 0)
        steps += 1
        total += reward
        if terminated or truncated:
            break
    assert terminated == cli["reached"] and steps == cli["decisions"]
    assert total == -steps
    final = cli["final_state"]
    assert list(obs) == [final["theta1"], final["theta2"], final["dtheta1"], final["dtheta2"]]


def test_double_pole_balancing_to_the_cap_is_a_truncation():
    env = testbed.DoublePole(max_decisions=6)
    env.reset(seed=0)
    # Pushes left and right in turn keep the poles up for 6 decisions (0.12 s).
    for step in range(6):
        obs, reward, terminated, truncated, info = env.step(step % 2)
        assert reward == 1.0
    assert truncated and not terminated and info["end_cause"] == "balanced"
    always_left = testbed.DoublePole()
    _, steps, terminated, info = always_hold_episode(always_left, seed=0)
    assert terminated and info["end_cause"] == "fell" and steps < 100


def test_keyword_arguments_are_the_tasks_config_keys():
    env = testbed.Keepaway(keepers=4, takers=3, profile="v15", noise="off")
    assert env.config["keepaway.keepers"] == 4 and env.config["keepaway.profile"] == "v15"
    assert env.observation_space.shape == (4 * 4 + 2 * 3 - 3,) and env.action_space.n == 4
    assert testbed.AcrobotHeight(case=2).config["acrobot.case"] == 2
    assert testbed.DoublePole(velocities=False).observation_space.shape == (3,)


def test_bad_input_is_a_python_exception_naming_what_is_allowed():
    with pytest.raises(TypeError, match="unexpected keyword argument 'lenght'.*length"):
        testbed.Keepaway(lenght=20)
    with pytest.raises(ValueError, match="keepaway.keepers"):
        testbed.Keepaway(keepers=0)
    with pytest.raises(ValueError, match="acrobot.engine"):
        testbed.AcrobotHeight(engine="bullet")
    with pytest.raises(TypeError, match="keepaway.length"):
        testbed.Keepaway(length={"a": 1})
    env = testbed.Keepaway()
    with pytest.raises(ValueError, match="before reset"):
        env.step(0)
    env.reset(seed=1)
    with pytest.raises(ValueError, match="out of range.*0 to 2"):
        env.step(3)
    with pytest.raises(ValueError, match=r"action 1180591620717411303424 is out of range"):
        env.step(2**70)  # past 64 bits: still the message, not pybind11's
    with pytest.raises(ValueError, match="out of range"):
        env.step(-1)
    with pytest.raises(TypeError, match="must be an integer"):
        env.step(0.5)
    with pytest.raises(ValueError, match="unknown options"):
        env.reset(options={"episodes": 1})
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=-1)
    always_hold_episode(env, seed=1)
    with pytest.raises(ValueError, match="after the episode ended"):
        env.step(0)
    env.close()
    with pytest.raises(ValueError, match="closed"):
        env.reset()
    with pytest.raises(ValueError, match="nowhere.json"):
        testbed.load_policy("nowhere.json")


def test_a_trained_policy_file_plays_as_testbed_eval_plays_it():
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "run")
        run_cli("train", os.path.join(os.environ.get("TESTBED_SOURCE_DIR", "."),
                                      "assets/doublepole/neat-velocity.toml"),
                "--set", "train.generations=3", "--out", out, "--quiet")
        policy = testbed.load_policy(os.path.join(out, "champion.json"))
        twin = testbed.load_policy(os.path.join(out, "champion.json"))
        cli = json.loads(run_cli("eval", os.path.join(out, "champion.json"), "--json"))
    assert policy.task == "doublepole" and policy.algorithm == "neat"
    assert policy.task_id == "doublepole-v1"
    env = testbed.DoublePole(force_levels=101)
    obs, _ = env.reset(seed=0)
    balanced = 0.0
    while True:
        obs, reward, terminated, truncated, info = env.step(policy.act(obs))
        balanced += reward
        if terminated or truncated:
            break
    assert balanced == cli["balanced_decisions"]
    with pytest.raises(ValueError, match=r"shape \(2,\)"):
        policy.act(np.zeros(2))
    # trace() gives the action and the network's outputs, as eval --trace prints them.
    obs, _ = env.reset(seed=0)
    action, text = policy.trace(obs)
    assert action == twin.act(obs)
    assert "outputs:" in text and f"-> action {action}" in text


def test_train_and_evaluate_from_python_are_the_cli_s_runs_and_evaluations(tmp_path):
    config = os.path.join(os.environ.get("TESTBED_SOURCE_DIR", "."),
                          "assets/experiments/quick-neat.toml")
    overrides = {"train.generations": 2, "neat.population": 10}
    summary = testbed.train(config, tmp_path / "py", seed=4, overrides=overrides)
    run_cli("train", config, "--seed", "4", "--set", "train.generations=2", "--set",
            "neat.population=10", "--out", str(tmp_path / "cli"), "--quiet")
    champion = (tmp_path / "py" / "champion.json").read_bytes()
    assert champion == (tmp_path / "cli" / "champion.json").read_bytes()
    assert summary["task_id"] == "keepaway-v2"
    episodes_out = tmp_path / "episodes.jsonl"
    run_cli("keepaway", "eval", "--policy", str(tmp_path / "cli" / "champion.json"),
            "--episodes", "30", "--seed", "3", "--episodes-out", str(episodes_out))
    cli = [json.loads(line) for line in episodes_out.read_text().splitlines()]
    for threads in (1, 2):
        ours = testbed.evaluate(tmp_path / "py" / "champion.json", episodes=30, seed=3,
                                threads=threads)
        assert [(o["simulated_s"], o["decisions"], o["end_cause"]) for o in ours] == [
            (e["duration_s"], e["decisions"], e["end_cause"]) for e in cli]
    with pytest.raises(ValueError, match="keepaway.keepers"):
        testbed.evaluate(tmp_path / "py" / "champion.json", episodes=2, keepers=99)
    with pytest.raises(ValueError, match="episodes 0"):
        testbed.evaluate(tmp_path / "py" / "champion.json", episodes=0)
    with pytest.raises(ValueError, match="nowhere.toml"):
        testbed.train(tmp_path / "nowhere.toml", tmp_path / "x")


def test_named_start_sets_start_episodes_from_their_states():
    sets = testbed.AcrobotHeight.start_sets()
    assert set(sets) == {"hanging", "generalisation"}
    assert sets["generalisation"][1].shape == (100, 4)
    env = testbed.AcrobotHeight(engine="rk4")
    obs, _ = env.reset(seed=1, options={"start": ("generalisation", 7)})
    assert list(obs) == list(sets["generalisation"][1][7])
    assert testbed.DoublePole.start_sets()["generalisation"][1].shape == (625, 6)
    assert testbed.Keepaway.start_sets() == {}
    with pytest.raises(ValueError, match="allowed: 0 to 99"):
        env.reset(options={"start": ("generalisation", 100)})
    with pytest.raises(ValueError, match="no start set 'upright'"):
        env.reset(options={"start": ("upright", 0)})
    # A start drawn as the point population draws them: at rest, theta1 anywhere, and the
    # same for the same seed and episode.
    obs, _ = env.reset(seed=3, options={"start": "drawn"})
    assert list(obs[1:]) == [0.0, 0.0, 0.0] and -np.pi <= obs[0] <= np.pi
    again, _ = env.reset(seed=3, options={"start": "drawn"})
    other, _ = env.reset(options={"start": "drawn"})
    assert list(again) == list(obs) and other[0] != obs[0]
    with pytest.raises(ValueError, match="draws no random starts"):
        testbed.DoublePole().reset(options={"start": "drawn"})
    for bogus in ("bogus", {"x": 1}, [0.0, "a", 0.0, 0.0], 3.0):
        with pytest.raises(ValueError, match=r"is not a start \(allowed: 'drawn', a \(start set"):
            env.reset(options={"start": bogus})
    with pytest.raises(ValueError, match="needs 4 values"):
        env.reset(options={"start": [0.0, 1.0]})
