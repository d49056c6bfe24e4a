"""Env throughput: steps/s through ``gymnasium.make``, the batched vector env and SB3 PPO.

Usage: ``python benchmarks/bench_env.py [--steps 2000] [--num-envs 64] [--repeats 3]
[--ppo-steps 4096] [--no-ppo]``

Three action patterns, because the plant's cost depends on them: ``zero`` (valves shut:
the integrator's exact quiet path), ``saturated`` (±1 held for 0.5 s: few valve switchings)
and ``random`` (a new duty every period: a plunger in flight every period, fine substeps).
``plant only`` is the bare ``step_batch`` kernel on the same actions: the ceiling any env
bookkeeping can approach. Every figure is the best of ``--repeats`` runs (the machine is
shared) of CPU time of this process (``--clock wall`` for wall time): steps per
CPU-second = steps/s on one core. torch is limited to ``--torch-threads`` (1) threads.

The PPO rows run SB3 PPO with its defaults (``MlpPolicy``, one env) for ``--ppo-steps``
steps on ``PneumoActuator-v1`` and on :class:`TrivialEnv`, an env with the same spaces
whose step costs nothing; their ratio is the share of PPO's speed the env leaves.
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym
import numpy as np
from gymnasium import spaces

import pneumo_env  # noqa: F401  (registers the IDs)
from pneumo_env.params import PlantParams
from pneumo_env.physics.batch import step_batch
from pneumo_env.plant import rest_state

KINDS = ("zero", "saturated", "random")
CLOCK = [time.process_time]
"""The clock of every measurement: CPU time of this process by default (``--clock cpu``),
which a shared, loaded machine disturbs far less than wall time (``--clock wall``)."""


def _actions(kind: str, n_steps: int, n_envs: int, seed: int = 0) -> np.ndarray:
    if kind == "zero":
        return np.zeros((n_steps, n_envs, 1), np.float32)
    if kind == "saturated":
        sign = np.where((np.arange(n_steps) // 25) % 2 == 0, 1.0, -1.0)
        return np.repeat(sign[:, None, None], n_envs, axis=1).astype(np.float32)
    rng = np.random.default_rng(seed)
    return rng.uniform(-1.0, 1.0, (n_steps, n_envs, 1)).astype(np.float32)


def _best(fn: object, repeats: int) -> float:
    return max(fn() for _ in range(repeats))  # type: ignore[operator]


def bench_single(env_id: str, kind: str, n_steps: int) -> float:
    """Steps/s of one ``gymnasium.make`` env."""
    env = gym.make(env_id)
    env.reset(seed=0)
    actions = _actions(kind, n_steps, 1)
    env.step(actions[0, 0])  # warm-up (numba cache load)
    t0 = CLOCK[0]()
    for a in actions:
        _, _, term, trunc, _ = env.step(a[0])
        if term or trunc:
            env.reset()
    return n_steps / (CLOCK[0]() - t0)


def bench_vector(env_id: str, kind: str, n_steps: int, num_envs: int) -> float:
    """Sub-env steps/s of the native vector env (all on one core)."""
    envs = gym.make_vec(env_id, num_envs=num_envs)
    envs.reset(seed=0)
    actions = _actions(kind, n_steps, num_envs)
    envs.step(actions[0])
    t0 = CLOCK[0]()
    for a in actions:
        envs.step(a)
    return n_steps * num_envs / (CLOCK[0]() - t0)


def bench_plant(kind: str, n_steps: int, num_envs: int) -> float:
    """Plant periods/s of the bare ``step_batch`` kernel (no env at all)."""
    params = PlantParams()
    rng = np.random.default_rng(0)
    x0 = rng.uniform(0.0, 1.0, num_envs) * params.cylinder.stroke_m
    ys = np.array([rest_state(params, x) for x in x0])
    ps = np.tile(params.to_array(), (num_envs, 1))
    counts = np.zeros((num_envs, 2), np.int64)
    actions = _actions(kind, n_steps, num_envs)[:, :, 0].astype(np.float64)
    duties = np.zeros((num_envs, 2))
    step_batch(ys, ps, duties, counts)
    t0 = CLOCK[0]()
    for u in actions:
        duties[:, 0] = np.maximum(u, 0.0)
        duties[:, 1] = np.maximum(-u, 0.0)
        step_batch(ys, ps, duties, counts)
    return n_steps * num_envs / (CLOCK[0]() - t0)


class TrivialEnv(gym.Env[np.ndarray, np.ndarray]):
    """The spaces of ``PneumoActuator-v1``, a step that costs nothing, 500-step episodes."""

    def __init__(self, observation_space: spaces.Box, action_space: spaces.Box) -> None:
        self.observation_space = observation_space
        self.action_space = action_space
        self._obs = np.zeros(observation_space.shape, np.float32)

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple:
        super().reset(seed=seed)
        return self._obs.copy(), {}

    def step(self, action: np.ndarray) -> tuple:
        return self._obs.copy(), 0.0, False, False, {}


def bench_ppo(env: gym.Env, n_steps: int) -> float:
    """Steps/s of ``PPO("MlpPolicy", env).learn(n_steps)`` (SB3 defaults, CPU)."""
    from stable_baselines3 import PPO

    model = PPO("MlpPolicy", env, seed=0, device="cpu", verbose=0)
    t0 = CLOCK[0]()
    model.learn(total_timesteps=n_steps)
    return n_steps / (CLOCK[0]() - t0)


def ppo_rows(env_id: str, n_steps: int, repeats: int, threads: int) -> tuple[float, float]:
    """Best-of-``repeats`` PPO steps/s on ``env_id`` and on its trivial twin (interleaved)."""
    import torch

    torch.set_num_threads(threads)
    real = gym.make(env_id)
    if "TrivialSpaces-v0" not in gym.registry:  # same wrappers as gym.make(env_id)
        gym.register("TrivialSpaces-v0", entry_point=TrivialEnv, max_episode_steps=500)
    trivial = gym.make(
        "TrivialSpaces-v0",
        observation_space=real.observation_space,
        action_space=real.action_space,
    )
    best_real = best_trivial = 0.0
    for _ in range(repeats):
        best_real = max(best_real, bench_ppo(real, n_steps))
        best_trivial = max(best_trivial, bench_ppo(trivial, n_steps))
    return best_real, best_trivial


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env-id", default="PneumoActuator-v1")
    parser.add_argument("--steps", type=int, default=2000, help="steps per measurement")
    parser.add_argument("--num-envs", type=int, default=64)
    parser.add_argument("--repeats", type=int, default=3, help="best of this many runs")
    parser.add_argument("--ppo-steps", type=int, default=4096)
    parser.add_argument("--no-ppo", action="store_true", help="skip the PPO rows")
    parser.add_argument("--torch-threads", type=int, default=1)
    parser.add_argument("--clock", choices=("cpu", "wall"), default="cpu")
    args = parser.parse_args()
    n, r = args.num_envs, args.repeats
    CLOCK[0] = time.process_time if args.clock == "cpu" else time.perf_counter
    vec_steps = max(args.steps // 10, 20)
    print(f"{args.env_id}: steps/s per core ({args.clock} clock), best of {r}, 1 step = 20 ms")
    header = f"{'actions':<10} {'gym.make':>10} {'vector N=' + str(n):>14} {'ratio':>7}"
    print(f"{header} {'plant only N=' + str(n):>18}")
    for kind in KINDS:
        single = _best(lambda k=kind: bench_single(args.env_id, k, args.steps), r)
        vector = _best(lambda k=kind: bench_vector(args.env_id, k, vec_steps, n), r)
        plant = _best(lambda k=kind: bench_plant(k, vec_steps, n), r)
        print(f"{kind:<10} {single:>10.0f} {vector:>14.0f} {vector / single:>6.1f}x {plant:>18.0f}")
    if not args.no_ppo:
        real, trivial = ppo_rows(args.env_id, args.ppo_steps, r, args.torch_threads)
        threads = args.torch_threads
        print(f"SB3 PPO defaults, {args.ppo_steps} steps, best of {r}, torch {threads} thread(s):")
        print(f"  {args.env_id}: {real:.0f} steps/s; trivial env: {trivial:.0f} steps/s;")
        print(f"  ratio {real / trivial:.1%}")


if __name__ == "__main__":
    main()
