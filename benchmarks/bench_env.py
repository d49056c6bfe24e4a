"""Env throughput: steps/s through ``gymnasium.make`` and the batched vector env (one core).

Usage: ``python benchmarks/bench_env.py [--steps 2000] [--num-envs 64]``

Three action patterns, because the plant's cost depends on them: ``zero`` (valves shut:
the integrator's exact quiet path), ``saturated`` (±1 held for 0.5 s: few valve switchings)
and ``random`` (a new duty every period: a plunger in flight every period, fine substeps).
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym
import numpy as np

import pneumo_env  # noqa: F401  (registers the IDs)


def _actions(kind: str, n_steps: int, n_envs: int, seed: int = 0) -> np.ndarray:
    if kind == "zero":
        return np.zeros((n_steps, n_envs, 1), np.float32)
    if kind == "saturated":
        sign = np.where((np.arange(n_steps) // 25) % 2 == 0, 1.0, -1.0)
        return np.repeat(sign[:, None, None], n_envs, axis=1).astype(np.float32)
    rng = np.random.default_rng(seed)
    return rng.uniform(-1.0, 1.0, (n_steps, n_envs, 1)).astype(np.float32)


def bench_single(env_id: str, kind: str, n_steps: int) -> float:
    """Steps/s of one ``gymnasium.make`` env."""
    env = gym.make(env_id)
    env.reset(seed=0)
    actions = _actions(kind, n_steps, 1)
    env.step(actions[0, 0])  # warm-up (numba cache load)
    t0 = time.perf_counter()
    for a in actions:
        _, _, term, trunc, _ = env.step(a[0])
        if term or trunc:
            env.reset()
    return n_steps / (time.perf_counter() - t0)


def bench_vector(env_id: str, kind: str, n_steps: int, num_envs: int) -> float:
    """Sub-env steps/s of the native vector env (all on one core)."""
    envs = gym.make_vec(env_id, num_envs=num_envs)
    envs.reset(seed=0)
    actions = _actions(kind, n_steps, num_envs)
    envs.step(actions[0])
    t0 = time.perf_counter()
    for a in actions:
        envs.step(a)
    return n_steps * num_envs / (time.perf_counter() - t0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env-id", default="PneumoActuator-v0")
    parser.add_argument("--steps", type=int, default=2000, help="steps per measurement")
    parser.add_argument("--num-envs", type=int, default=64)
    args = parser.parse_args()
    print(f"{args.env_id}: env steps/s on one core (1 step = 20 ms simulated)")
    print(f"{'actions':<10} {'gym.make':>12} {'vector N=' + str(args.num_envs):>14}")
    for kind in ("zero", "saturated", "random"):
        single = bench_single(args.env_id, kind, args.steps)
        vector = bench_vector(args.env_id, kind, max(args.steps // 10, 20), args.num_envs)
        print(f"{kind:<10} {single:>12.0f} {vector:>14.0f}")


if __name__ == "__main__":
    main()
