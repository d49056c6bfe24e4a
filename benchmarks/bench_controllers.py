"""Cost of the classic controllers' ``predict`` per step and row, and of the oracle per period.

Usage::

    python benchmarks/bench_controllers.py [--steps 400] [--batches 1 8 64] [--repeats 3]
        [--oracle-periods 300] [--oracle-envs 1 4] [--threads 1 2] [--no-oracle]

Controllers: every classic controller (the tuned configs, plus ``fuzzy_i_exact``, the fuzzy-I
with its exact min/max centre-of-gravity inference instead of the map) is fed a fixed,
seeded sequence of observations (reference steps, a lagging noisy position, random episode
starts) in batches of 1, 8 and 64 rows; the figure is CPU time of this process per
``predict`` call divided by the rows, in µs, best of ``--repeats``.

Oracle: :class:`~baselines.oracle.OracleController` on ``PneumoActuator-v1`` (random steps,
seed 0), ``observe`` + ``predict`` timed per PWM period (the env's step is not counted),
best of ``--repeats``; for ``--oracle-envs`` n > 1 on ``gym.make_vec(ID, num_envs=n)`` (an
implementation that controls one env only prints ``n/a``), per period of all n envs and per
env: serially, then with ``OracleController.parallel`` (rows in ``numba.prange``) at each
``--threads`` count (``numba.set_num_threads``; wall time is the figure that can improve, CPU
time is printed beside it; ``NUMBA_THREADING_LAYER=workqueue`` avoids OpenMP's spinning on a
busy machine).

The script uses only the public API, so the same file measures an older checkout:
``PYTHONPATH=<old checkout> python benchmarks/bench_controllers.py``.
"""

from __future__ import annotations

import argparse
import contextlib
import time
from dataclasses import replace
from typing import Any

import gymnasium as gym
import numba
import numpy as np

import pneumo_env  # noqa: F401  (registers the IDs)
from baselines import FuzzyIController, make_config, make_policy

CLASSIC = ("pid", "fuzzy_i", "fuzzy_i_exact", "p_feedforward", "gain_scheduled")
RESISTANCE = ("resistance_feedforward",)
ORACLE_ID = "PneumoActuator-v1"


def observations(n_steps: int, n_rows: int, dim: int, seed: int = 0) -> np.ndarray:
    """(n_steps, n_rows, dim) float32 observations: reference steps, a lagging noisy position."""
    rng = np.random.default_rng(seed)
    ref = np.empty((n_steps, n_rows))
    pos = np.empty((n_steps, n_rows))
    r = rng.uniform(0.05, 0.95, n_rows)
    y = rng.uniform(0.0, 1.0, n_rows)
    for k in range(n_steps):
        jump = rng.uniform(size=n_rows) < 0.02
        r = np.where(jump, rng.uniform(0.05, 0.95, n_rows), r)
        y = y + 0.15 * (r - y) + rng.normal(0.0, 0.003, n_rows)
        ref[k], pos[k] = r, y
    obs = np.zeros((n_steps, n_rows, dim), dtype=np.float32)
    obs[..., 0], obs[..., 1], obs[..., 2] = pos, ref, ref - pos
    if dim >= 6:
        obs[..., 4:6] = rng.uniform(0.9, 1.3, (n_steps, n_rows, 2))
    return obs


def make_controller(name: str) -> Any:
    if name == "fuzzy_i_exact":
        return FuzzyIController(replace(make_config("fuzzy_i"), map_errors=0))
    return make_policy(name)


def time_controller(name: str, n_rows: int, n_steps: int, repeats: int) -> float:
    """Best CPU µs per predict call and row."""
    dim = 6 if name in RESISTANCE else 4
    obs = observations(n_steps, n_rows, dim)
    starts = np.random.default_rng(1).uniform(size=(n_steps, n_rows)) < 0.01
    starts[0] = True
    best = np.inf
    policy = make_controller(name)
    policy.predict(obs[0], None, starts[0], True)  # warm up (numba, caches)
    for _ in range(repeats):
        policy.reset()
        c0 = time.process_time()
        for k in range(n_steps):
            policy.predict(obs[k], None, starts[k], True)
        best = min(best, time.process_time() - c0)
    return 1e6 * best / (n_steps * n_rows)


def time_oracle(
    n_envs: int, n_periods: int, repeats: int, parallel: bool = False
) -> tuple[float, float] | None:
    """Best (wall, CPU) ms of observe + predict per period of all ``n_envs`` envs."""
    oracle = make_policy("oracle")
    if parallel:
        if not hasattr(oracle, "parallel"):
            return None
        oracle.parallel = True
    env = (
        gym.make(ORACLE_ID, disable_env_checker=True)
        if n_envs == 1
        else gym.make_vec(ORACLE_ID, num_envs=n_envs)
    )
    best_wall, best_cpu = np.inf, np.inf
    try:
        oracle.bind(env)
        for rep in range(repeats + 1):  # the first run warms up
            obs, info = env.reset(seed=0)
            oracle.reset()
            wall = cpu = 0.0
            start = np.ones(n_envs, dtype=bool) if n_envs > 1 else np.array([True])
            for _ in range(n_periods):
                t0, c0 = time.perf_counter(), time.process_time()
                oracle.observe(env, info)
                try:
                    action, _ = oracle.predict(obs, None, start, True)
                except ValueError:
                    return None  # an oracle that controls a single env only
                wall += time.perf_counter() - t0
                cpu += time.process_time() - c0
                start = np.zeros_like(start)
                obs, _, _, _, info = env.step(action)
            if rep > 0:
                best_wall, best_cpu = min(best_wall, wall), min(best_cpu, cpu)
    finally:
        env.close()
    return 1e3 * best_wall / n_periods, 1e3 * best_cpu / n_periods


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--steps", type=int, default=400)
    p.add_argument("--batches", type=int, nargs="+", default=[1, 8, 64])
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--controllers", nargs="+", default=[*CLASSIC, *RESISTANCE])
    p.add_argument("--oracle-periods", type=int, default=300)
    p.add_argument("--oracle-envs", type=int, nargs="+", default=[1, 4])
    p.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    p.add_argument("--no-oracle", action="store_true")
    args = p.parse_args(argv)
    print("µs per step per row (CPU time, best of repeats)")
    print(f"{'controller':24s}" + "".join(f"{f'n={b}':>10s}" for b in args.batches))
    for name in args.controllers:
        cells = [time_controller(name, b, args.steps, args.repeats) for b in args.batches]
        print(f"{name:24s}" + "".join(f"{c:10.2f}" for c in cells), flush=True)
    if args.no_oracle:
        return 0
    print(f"\noracle on {ORACLE_ID}, ms per period (observe + predict), best of repeats")
    runs = [(1, False)] + [(t, True) for t in args.threads if t <= numba.config.NUMBA_NUM_THREADS]
    for threads, parallel in runs:
        numba.set_num_threads(threads)
        mode = f"parallel, {threads} thread(s)" if parallel else "serial"
        for n in args.oracle_envs:
            if parallel and n == 1:
                continue  # rows are what runs in parallel
            r = time_oracle(n, args.oracle_periods, args.repeats, parallel)
            if r is None:
                print(f"{mode:24s} envs={n:3d}: n/a (single env only / no parallel search)")
                continue
            wall, cpu = r
            print(
                f"{mode:24s} envs={n:3d}: {wall:7.3f} ms wall, {cpu:7.3f} ms CPU per period; "
                f"per env {wall / n:7.3f} ms wall, {cpu / n:7.3f} ms CPU",
                flush=True,
            )
    with contextlib.suppress(ValueError):  # raised if no parallel region ran
        print(f"numba threading layer: {numba.threading_layer()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
