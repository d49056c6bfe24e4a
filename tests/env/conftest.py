"""Fixtures for the env tests."""

from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np
import pytest

import pneumo_env  # noqa: F401  (registers the IDs)
from pneumo_env.registration import LATEST_ENV_IDS


@pytest.fixture(params=LATEST_ENV_IDS)
def env_id(request: pytest.FixtureRequest) -> str:
    return request.param


@pytest.fixture
def strict_warnings():
    """Turn every warning into an error inside the test."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


def _rollout(env: gym.Env, seed: int, n: int, action_seed: int = 0) -> dict[str, np.ndarray]:
    """Reset with ``seed`` and take ``n`` random actions drawn from ``action_seed``."""
    rng = np.random.default_rng(action_seed)
    obs, _ = env.reset(seed=seed)
    out = {"obs": [obs], "reward": [], "pos": []}
    for _ in range(n):
        a = rng.uniform(env.action_space.low, env.action_space.high).astype(np.float32)
        obs, r, term, trunc, info = env.step(a)
        out["obs"].append(obs)
        out["reward"].append(r)
        out["pos"].append(info["state"]["piston_position_m"])
    return {k: np.array(v) for k, v in out.items()}


@pytest.fixture
def rollout():
    """``rollout(env, seed, n, action_seed=0)``: obs, rewards and positions of a random run."""
    return _rollout
