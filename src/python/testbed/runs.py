"""Training runs and evaluations from Python: the CLI's own code, in this process, with
the same files and the same results as ``testbed train`` and ``testbed keepaway eval``."""

import json
import os

from . import _testbed
from .envs import environment_class


def load_policy(path):
    """The policy a policy file holds (SBB, NEAT or Sarsa): ``act(observation) -> action``,
    with its ``task``, ``task_id``, ``algorithm`` and sizes."""
    return _testbed.Policy(os.fspath(path))


def evaluate(policy, task=None, episodes=100, seed=1, threads=1, **options):
    """Plays `episodes` episodes of `policy` (a policy file's path or ``load_policy``'s
    result) on its task, set up as in its training and then by `options` (the task's
    keyword arguments, as the environments take them). Episode i uses the random stream
    (seed, i), as ``testbed keepaway eval --policy FILE --seed S`` does, so the outcomes
    are those of the CLI for any thread count. Returns one dict per episode: reward,
    decisions, simulated_s, success, end_cause, terminal_state."""
    if not isinstance(policy, _testbed.Policy):
        policy = load_policy(policy)
    env_class = environment_class(task or policy.task)
    return _testbed.evaluate(policy, env_class.task, env_class.config_of(options),
                             f"testbed.evaluate({env_class.__name__})", int(episodes), int(seed),
                             int(threads))


def _toml(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return json.dumps(value)
    return repr(value)


def train(config, out, *, seed=None, threads=1, overrides=None, quiet=True):
    """Trains as ``testbed train CONFIG --out OUT [--seed S] [--threads N] [--set k=v ...]``
    does, writing the same run directory; returns its summary.json as a dict. Ctrl-C stops
    at the next generation with a checkpoint (KeyboardInterrupt; ``resume`` goes on)."""
    args = [os.fspath(config), "--out", os.fspath(out), "--threads", str(int(threads))]
    if seed is not None:
        args += ["--seed", str(int(seed))]
    for key, value in (overrides or {}).items():
        args += ["--set", f"{key}={_toml(value)}"]
    if quiet:
        args.append("--quiet")
    return _finish(_testbed.train(args), out)


def resume(out, *, threads=1, quiet=True):
    """Goes on with a stopped run directory, as ``testbed train --resume OUT``."""
    args = ["--resume", os.fspath(out), "--threads", str(int(threads))]
    if quiet:
        args.append("--quiet")
    return _finish(_testbed.train(args), out)


def _finish(code, out):
    if code == 130:
        raise KeyboardInterrupt(f"training stopped with a checkpoint in {out}; "
                                "testbed.resume(out) goes on")
    if code != 0:
        raise RuntimeError(f"training in {out} failed (exit {code}); its messages are above")
    with open(os.path.join(os.fspath(out), "summary.json")) as f:
        return json.load(f)
