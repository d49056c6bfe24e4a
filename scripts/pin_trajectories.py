"""Record pinned same-seed trajectories of the registered ``-v0`` environments.

The file ``tests/env/data/pinned_v0.npz`` was written by this script at commit 93bdc52, before
the episode engine replaced the single and vector envs' step code; ``tests/env/test_pinned.py``
checks that today's code reproduces it bit for bit. Rerun only to pin a deliberate change::

    python scripts/pin_trajectories.py tests/env/data/pinned_v0.npz
"""

from __future__ import annotations

import argparse

import gymnasium as gym
import numpy as np

import pneumo_env  # noqa: F401  (registers the IDs)

CASES = {
    "nominal_signed": ("PneumoActuator-v0", 3, 300, {}),
    "randomized_full_obs": (
        "PneumoActuatorRandomized-v0",
        7,
        300,
        {
            "history": 4,
            "include_coil_resistance": True,
            "privileged": True,
            "quantization_step": 0.001,
        },
    ),
    "nominal_two_channel": ("PneumoActuator-v0", 11, 200, {"action_mode": "two_channel"}),
}
VECTOR_CASE = ("PneumoActuatorRandomized-v0", 5, 4, 600, {"history": 2})


def run_single(env_id: str, seed: int, steps: int, kwargs: dict) -> dict[str, np.ndarray]:
    env = gym.make(env_id, **kwargs)
    act_rng = np.random.default_rng(seed + 1000)
    obs, info = env.reset(seed=seed)
    out = {"obs": [obs], "reward": [], "pressure": [], "openings": []}
    for _ in range(steps):
        a = act_rng.uniform(env.action_space.low, env.action_space.high).astype(np.float32)
        obs, r, _, _, info = env.step(a)
        out["obs"].append(obs)
        out["reward"].append(r)
        out["pressure"].append(info["state"]["cylinder_pressure_pa"])
        out["openings"].append((info["openings"]["supply"], info["openings"]["exhaust"]))
    return {k: np.array(v) for k, v in out.items()}


def run_vector(env_id: str, seed: int, n: int, steps: int, kwargs: dict) -> dict[str, np.ndarray]:
    env = gym.make_vec(env_id, num_envs=n, **kwargs)
    act_rng = np.random.default_rng(seed + 1000)
    obs, info = env.reset(seed=seed)
    out = {"obs": [obs], "reward": [], "truncated": [], "pressure": [], "openings": []}
    for _ in range(steps):
        a = act_rng.uniform(-1.0, 1.0, (n, 1)).astype(np.float32)
        obs, r, _, trunc, info = env.step(a)
        out["obs"].append(obs)
        out["reward"].append(r)
        out["truncated"].append(trunc)
        out["pressure"].append(info["state"]["cylinder_pressure_pa"])
        out["openings"].append(
            np.stack([info["openings"]["supply"], info["openings"]["exhaust"]], axis=1)
        )
    return {k: np.array(v) for k, v in out.items()}


def record() -> dict[str, np.ndarray]:
    data = {}
    for name, (env_id, seed, steps, kwargs) in CASES.items():
        for key, value in run_single(env_id, seed, steps, kwargs).items():
            data[f"{name}/{key}"] = value
    env_id, seed, n, steps, kwargs = VECTOR_CASE
    for key, value in run_vector(env_id, seed, n, steps, kwargs).items():
        data[f"vector/{key}"] = value
    return data


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("out")
    np.savez_compressed(parser.parse_args().out, **record())


if __name__ == "__main__":
    main()
