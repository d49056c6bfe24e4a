"""Run policies (anything with SB3's ``predict``) on the registered envs and collect traces.

The loop uses only the documented env API: ``gym.make``, ``reset``, ``step``, the
observation and ``info["state"]`` / ``info["openings"]``. A policy that defines
``observe(env, info)`` (the oracle) is handed every ``info``; a policy's ``env_kwargs``
attribute (e.g. ``{"include_coil_resistance": True}``) is merged into the env's arguments.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import numpy as np

import pneumo_env  # noqa: F401  (registers the IDs)

DRIVING_CASE_ID = "PneumoDrivingCase-v1"
STEP_TEST_ID = "PneumoActuator-v1"
DEFAULT_STEPS = (
    (0.0, 0.2), (0.2, 0.5), (0.5, 0.8), (0.8, 0.95), (0.95, 0.6),
    (0.6, 0.3), (0.3, 0.05), (0.5, 0.52), (0.5, 0.47),
)  # fmt: skip
"""(start, target) step tests [fraction of stroke]: large, small and near the stops."""


@dataclass
class Trajectory:
    """Per-period samples of one episode (index 0 = after reset)."""

    time_s: np.ndarray
    reference: np.ndarray
    position: np.ndarray
    """True piston position [fraction of stroke] (from ``info["state"]``)."""
    action: np.ndarray
    """Signed duty applied in the period that ends at this sample (0 at index 0)."""
    supply_openings: np.ndarray
    exhaust_openings: np.ndarray
    seed: int
    wall_time_s: float
    episode_params: dict[str, Any] = field(default_factory=dict)


def policy_name(policy: Any) -> str:
    return str(getattr(policy, "name", type(policy).__name__))


def run_episode(
    policy: Any,
    env_id: str = DRIVING_CASE_ID,
    *,
    seed: int = 0,
    n_steps: int | None = None,
    env_kwargs: dict[str, Any] | None = None,
    reset_options: dict[str, Any] | None = None,
    progress: bool = False,
) -> Trajectory:
    """One episode of ``policy`` on ``env_id``.

    Args:
        policy: object with ``predict(obs, state, episode_start, deterministic)``.
        env_id: registered ID.
        seed: ``reset(seed=...)``.
        n_steps: periods to run (default: the registration's time limit).
        env_kwargs: extra ``gym.make`` keyword arguments (merged over ``policy.env_kwargs``).
        reset_options: ``reset(options=...)``.
        progress: show a tqdm bar.
    """
    kwargs = {**getattr(policy, "env_kwargs", {}), **(env_kwargs or {})}
    env = gym.make(env_id, disable_env_checker=True, **kwargs)
    try:
        limit = env.spec.max_episode_steps if env.spec is not None else None
        n = int(n_steps if n_steps is not None else (limit or 500))
        obs, info = env.reset(seed=seed, options=reset_options)
        stroke = env.unwrapped.params.cylinder.stroke_m
        observe = getattr(policy, "observe", None)
        if hasattr(policy, "bind"):
            policy.bind(env)  # the policy reads this env's observation layout
        if hasattr(policy, "reset"):
            policy.reset()
        if observe is not None:
            observe(env, info)
        ref = np.empty(n + 1)
        pos = np.empty(n + 1)
        act = np.zeros(n + 1)
        ops = np.zeros((n + 1, 2), dtype=np.int64)
        ref[0] = obs[1]
        pos[0] = info["state"]["piston_position_m"] / stroke
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=n, desc=policy_name(policy), unit="period", mininterval=0.5)
        start = time.perf_counter()
        episode_start = np.array([True])
        k = 0
        for k in range(1, n + 1):
            action, _ = policy.predict(obs, None, episode_start, True)
            episode_start = np.array([False])
            obs, _, terminated, truncated, info = env.step(action)
            if observe is not None:
                observe(env, info)
            ref[k] = obs[1]
            pos[k] = info["state"]["piston_position_m"] / stroke
            act[k] = float(np.asarray(action).reshape(-1)[0])
            o = info["openings"]
            ops[k, 0], ops[k, 1] = o["supply"], o["exhaust"]
            if bar is not None and k % 1000 == 0:
                bar.update(1000)
            if terminated or (truncated and k < n):
                break
        wall = time.perf_counter() - start
        if bar is not None:
            bar.update(k - bar.n)
            bar.close()
        m = k + 1
        period = env.unwrapped.params.period_s
        return Trajectory(
            time_s=np.arange(m) * period,
            reference=ref[:m],
            position=pos[:m],
            action=act[:m],
            supply_openings=ops[:m, 0],
            exhaust_openings=ops[:m, 1],
            seed=seed,
            wall_time_s=wall,
            episode_params=dict(info.get("episode_params", {})),
        )
    finally:
        env.close()


def run_step_test(
    policy: Any,
    start: float,
    target: float,
    *,
    hold_s: float = 3.0,
    seed: int = 0,
    env_kwargs: dict[str, Any] | None = None,
) -> Trajectory:
    """Start at rest at ``start`` and hold the reference at ``target`` for ``hold_s``."""
    n = round(hold_s / 0.02)
    return run_episode(
        policy,
        STEP_TEST_ID,
        seed=seed,
        n_steps=n,
        env_kwargs={"episode_steps": n, **(env_kwargs or {})},
        reset_options={"initial_position": start, "reference": np.full(n + 1, target)},
    )
