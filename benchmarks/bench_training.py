"""SB3 PPO's rollout speed on the native vector env against DummyVecEnv of single envs.

Usage: ``python benchmarks/bench_training.py [--n-envs 8] [--steps 16384] [--repeats 3]``

PPO (``MlpPolicy``, ``n_steps=256`` per env, torch on one thread) learns ``--steps`` steps on
``PneumoActuatorRandomized-v1`` from (a) ``DummyVecEnv`` of ``--n-envs`` ``gymnasium.make``
envs and (b) :class:`agents.vec_env.NativeVecEnv` (one batched vector env). The rollout phase
(``collect_rollouts``: env steps and policy forward passes) and the whole ``learn`` call are
timed separately (process CPU time or ``--clock wall``, best of ``--repeats``): the update
phase does not depend on the env. ``--threads``: the native env's plant-step threads.
"""

from __future__ import annotations

import argparse
import time

CLOCK = [time.process_time]


def run(kind: str, n_envs: int, steps: int, threads: int) -> tuple[float, float]:
    import gymnasium as gym
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv

    import pneumo_env  # noqa: F401
    from agents.vec_env import NativeVecEnv

    torch.set_num_threads(1)
    env_id = "PneumoActuatorRandomized-v1"
    if kind == "dummy":
        venv = DummyVecEnv([lambda: gym.make(env_id) for _ in range(n_envs)])
    else:
        venv = NativeVecEnv(env_id, n_envs, {"threads": threads})
    venv.seed(0)
    model = PPO("MlpPolicy", venv, n_steps=256, batch_size=256, n_epochs=4, seed=0, device="cpu")
    rollout = [0.0]
    original = model.collect_rollouts

    def timed(*args, **kwargs):
        t0 = CLOCK[0]()
        out = original(*args, **kwargs)
        rollout[0] += CLOCK[0]() - t0
        return out

    model.collect_rollouts = timed
    t0 = CLOCK[0]()
    model.learn(steps)
    total = CLOCK[0]() - t0
    return steps / rollout[0], steps / total


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--n-envs", type=int, default=8)
    p.add_argument("--steps", type=int, default=16_384)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--threads", type=int, default=1, help="plant-step threads of the native env")
    p.add_argument("--clock", choices=("cpu", "wall"), default="cpu")
    args = p.parse_args()
    CLOCK[0] = time.process_time if args.clock == "cpu" else time.perf_counter
    res = {}
    for kind in ("dummy", "native"):
        best = [run(kind, args.n_envs, args.steps, args.threads) for _ in range(args.repeats)]
        res[kind] = (max(b[0] for b in best), max(b[1] for b in best))
    print(
        f"PPO, N = {args.n_envs}, native threads {args.threads}: env steps per second "
        f"({args.clock} clock, best of {args.repeats})"
    )
    print("| vec env | rollout phase | whole learn() |")
    print("|---|---|---|")
    for kind, (roll, total) in res.items():
        print(f"| {kind} | {roll:,.0f} | {total:,.0f} |")
    d, n = res["dummy"], res["native"]
    print(f"| native / dummy | {n[0] / d[0]:.2f}x | {n[1] / d[1]:.2f}x |")


if __name__ == "__main__":
    main()
