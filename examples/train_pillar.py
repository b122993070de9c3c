"""Train a small policy on `softjump/JumperPillar-v0` with the cross-entropy method (CEM).

The policy sees the episode's pillar (distance l_p, height h_p) and holds one supply command
u = tanh(w . [1, l_p / 0.1 m, h_p / 0.1 m]) for the whole episode, mapped onto the action
space (so it works whatever bounds the task's action spec has). CEM samples weights, scores
each on the same training seeds, drawn anew each iteration (episodes run two at a time in a Gymnasium async vector env),
and refits a Gaussian to the best. At the end the learned policy and the scripted one
(`softjump.suite.policies("jumper")["pillar"]`, which designs the inflation per pillar) are
scored on held-out seeds. Not part of CI: ~1 min per iteration on 2 cores. Usage:

    python examples/train_pillar.py [--iterations 3] [--population 6] [--seeds 2]
"""

from __future__ import annotations

import argparse
import time

import gymnasium
import numpy as np

import softjump.gym  # noqa: F401 (registers the ids)
from softjump import suite

ENV_ID = "softjump/JumperPillar-v0"


def features(pillar: np.ndarray) -> np.ndarray:
    """[1, l_p, h_p] scaled to order 1, per env (pillar: (N, 2) in m)."""
    return np.column_stack([np.ones(len(pillar)), pillar / 0.1])


def to_action(u: np.ndarray, space: gymnasium.spaces.Box) -> np.ndarray:
    """u in [-1, 1] per env -> actions (N, 1) spanning the single env's action bounds."""
    low, high = space.low[0], space.high[0]
    return (low + 0.5 * (u + 1.0) * (high - low))[:, None]


def returns(envs, weights: list[np.ndarray], seeds: list[int]) -> np.ndarray:
    """Episode return of each (weights, seed) pair, `envs.num_envs` episodes at a time."""
    jobs = [(w, s) for w in weights for s in seeds]
    space = envs.single_action_space
    totals = []
    for start in range(0, len(jobs), envs.num_envs):
        batch = jobs[start : start + envs.num_envs]
        batch += [batch[-1]] * (envs.num_envs - len(batch))  # pad the last batch
        obs, _ = envs.reset(seed=[s for _, s in batch])
        w = np.stack([w for w, _ in batch])
        u = np.tanh(np.einsum("ij,ij->i", w, features(obs["pillar"])))
        done = np.zeros(envs.num_envs, bool)
        total = np.zeros(envs.num_envs)
        while not done.all():
            obs, reward, terminated, truncated, _ = envs.step(to_action(u, space))
            total += np.where(done, 0.0, reward)
            done |= terminated | truncated
        totals.extend(total[: len(jobs) - start])
    return np.array(totals).reshape(len(weights), len(seeds)).mean(axis=1)


def scripted_return(seed: int) -> float:
    """Return of the scripted (designed-inflation) policy on one seeded episode."""
    env = gymnasium.make(ENV_ID, flatten_observations=False).unwrapped
    env.reset(seed=seed)
    policy = suite.policies("jumper")["pillar"](env.dm_env)
    total, done = 0.0, False
    while not done:
        _, reward, terminated, truncated, _ = env.step(policy(env.time_step))
        total += reward
        done = terminated or truncated
    return total


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iterations", type=int, default=3, help="CEM iterations (3)")
    parser.add_argument("--population", type=int, default=6, help="candidates per iteration")
    parser.add_argument("--seeds", type=int, default=2, help="training episodes per candidate")
    parser.add_argument("--eval-seeds", type=int, default=2, help="held-out episodes (2)")
    args = parser.parse_args(argv)
    rng = np.random.default_rng(0)
    envs = gymnasium.make_vec(
        ENV_ID, num_envs=2, vectorization_mode="async", flatten_observations=False
    )
    mean, std = np.zeros(3), np.full(3, 1.0)
    start = time.perf_counter()
    try:
        for it in range(args.iterations):
            candidates = [mean + std * rng.standard_normal(3) for _ in range(args.population)]
            # Fresh training pillars each iteration (seeds < 1000; held-out ones are >= 1000).
            train_seeds = [int(s) for s in rng.integers(0, 1000, args.seeds)]
            scores = returns(envs, candidates, train_seeds)
            elite = np.argsort(scores)[-max(2, args.population // 3) :]
            mean = np.mean([candidates[i] for i in elite], axis=0)
            std = np.std([candidates[i] for i in elite], axis=0) + 0.05
            print(
                f"iteration {it + 1}: best {scores.max():.1f}, mean {scores.mean():.1f} "
                f"({time.perf_counter() - start:.0f} s)",
                flush=True,
            )
        eval_seeds = list(range(1000, 1000 + args.eval_seeds))
        learned = returns(envs, [mean], eval_seeds)[0]
    finally:
        envs.close()
    scripted = float(np.mean([scripted_return(s) for s in eval_seeds]))
    print(f"held-out return: CEM policy {learned:.1f}, scripted policy {scripted:.1f}")


if __name__ == "__main__":
    main()
