"""A whole 1800 s driving-case episode (90,000 steps) stays finite and truncates at its end."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest


def _policy(kind: str, rng: np.random.Generator, k: int) -> np.ndarray:
    if kind == "random":
        return rng.uniform(-1.0, 1.0, 1).astype(np.float32)
    if kind == "saturated":
        return np.array([1.0 if (k // 500) % 2 == 0 else -1.0], np.float32)
    return np.zeros(1, np.float32)


@pytest.mark.slow
@pytest.mark.parametrize(
    ("env_id", "kind"),
    [
        ("PneumoDrivingCaseRandomized-v1", "random"),
        ("PneumoDrivingCase-v1", "saturated"),
        ("PneumoDrivingCase-v1", "zero"),
    ],
)
def test_full_driving_case_episode(env_id: str, kind: str) -> None:
    env = gym.make(env_id)
    obs, _ = env.reset(seed=0)
    rng = np.random.default_rng(0)
    space = env.observation_space
    n_steps = env.spec.max_episode_steps
    assert n_steps == 90_000
    total = 0.0
    for k in range(n_steps):
        obs, reward, terminated, truncated, info = env.step(_policy(kind, rng, k))
        total += reward
        if not space.contains(obs):
            pytest.fail(f"step {k}: observation {obs} outside the observation space")
        assert not terminated
        if truncated:
            break
    assert k == n_steps - 1 and truncated
    assert info["time_s"] == pytest.approx(1800.0)
    assert np.isfinite(total)
    assert all(np.isfinite(v) for v in info["state"].values())
