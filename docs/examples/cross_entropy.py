"""The cross-entropy method on a testbed environment, through the vector API: a linear
policy (the action with the largest of W @ [observation, 1]), a Gaussian over W, each
generation's candidates played at once, one environment each, by testbed.vector; the best
fifth refits the Gaussian. Prints a line a generation and ends with the best mean's return
beside a random policy's.

    PYTHONPATH=build/python:../shared/python /usr/bin/python3 docs/examples/cross_entropy.py \\
        --env testbed/Acrobot-v1 --generations 10 --population 64

Acrobot-v1's return is minus the steps to the goal (−500 when it never gets there);
Keepaway-v2's is the episode's duration in seconds.
"""

import argparse

import numpy as np

import testbed


def episode_returns(env_id, weights, episodes, seed, threads):
    """Each candidate's mean return over `episodes` episodes: candidate c plays in
    environments c, c + C, ... of one vector, each environment one episode."""
    candidates = len(weights)
    n = candidates * episodes
    envs = testbed.vector.make(env_id, n, threads=threads)
    obs, _ = envs.reset(seed=seed)
    w = np.repeat(weights[None], episodes, axis=0).reshape(n, *weights.shape[1:])
    returns, done = np.zeros(n), np.zeros(n, dtype=bool)
    while not done.all():
        scores = np.einsum("nad,nd->na", w, np.hstack([obs, np.ones((n, 1))]))
        obs, rewards, terminated, truncated, _ = envs.step(np.argmax(scores, axis=1))
        returns += np.where(done, 0.0, rewards)  # an environment past its episode autoresets
        done |= terminated | truncated
    envs.close()
    return returns.reshape(episodes, candidates).mean(axis=0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--env", default="testbed/Acrobot-v1")
    ap.add_argument("--generations", type=int, default=10)
    ap.add_argument("--population", type=int, default=64)
    ap.add_argument("--episodes", type=int, default=2, help="episodes per candidate")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    probe = testbed.vector.make(a.env, 1)
    shape = (probe.single_action_space.n, probe.single_observation_space.shape[0] + 1)
    probe.close()
    rng = np.random.default_rng(a.seed)
    mean, std = np.zeros(shape), np.ones(shape)
    elite = max(2, a.population // 5)
    for g in range(a.generations):
        weights = mean + std * rng.standard_normal((a.population, *shape))
        returns = episode_returns(a.env, weights, a.episodes, a.seed + 1000 * g, a.threads)
        best = weights[np.argsort(returns)[-elite:]]
        mean, std = best.mean(axis=0), best.std(axis=0) + 0.05
        print(f"generation {g + 1}/{a.generations}: mean return {returns.mean():.2f}, "
              f"elite {np.sort(returns)[-elite:].mean():.2f}, best {returns.max():.2f}",
              flush=True)
    test_seed, test_episodes = 10**6, 20
    learned = episode_returns(a.env, mean[None], test_episodes, test_seed, a.threads)[0]
    random = episode_returns(a.env, rng.standard_normal((1, *shape)), test_episodes,
                             test_seed, a.threads)[0]
    print(f"result: {a.env}: the learned mean's return {learned:.2f} over {test_episodes} "
          f"test episodes (a random linear policy's: {random:.2f})")


if __name__ == "__main__":
    main()
