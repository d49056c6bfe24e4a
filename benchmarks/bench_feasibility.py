"""Cost of the feasibility check: the closed form, a randomised draw with and without it.

Usage: ``python benchmarks/bench_feasibility.py [--n 20000] [--repeats 3]``

Rows (µs per call, best of ``--repeats`` runs of CPU time of this process):

* ``assess`` — :func:`pneumo_env.feasibility.assess` on one ``TRAINING`` draw (closed form);
* ``draw`` — one ``TRAINING`` draw without the check (the draw code of ``sample``);
* ``sample`` — ``TRAINING.sample`` (draws, checks, redraws the infeasible ones);
* ``episode_summary`` — the summary of ``info["episode_params"]``, which includes ``assess``;
* ``env reset`` — ``PneumoActuatorRandomized-v0`` reset (one draw plus the reference);
* ``stroke-end duties`` — the simulated opening duties (not run at reset), per plant.
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym
import numpy as np

import pneumo_env  # noqa: F401  (registers the IDs)
from pneumo_env.analysis import stroke_end_opening_duties
from pneumo_env.feasibility import assess
from pneumo_env.params import PlantParams
from pneumo_env.randomization import TRAINING, episode_summary


def best_us(fn, n: int, repeats: int) -> float:
    best = float("inf")
    for _ in range(repeats):
        t0 = time.process_time()
        for _ in range(n):
            fn()
        best = min(best, time.process_time() - t0)
    return best / n * 1e6


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--n", type=int, default=20_000)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    base = PlantParams()
    rng = np.random.default_rng(0)
    params, noise = TRAINING.sample(rng, base)
    env = gym.make("PneumoActuatorRandomized-v0")
    env.reset(seed=0)
    stroke_end_opening_duties(params)  # compile
    rows = (
        ("assess", lambda: assess(params), args.n),
        ("draw", lambda: TRAINING._draw(rng, base), args.n // 4),
        ("sample", lambda: TRAINING.sample(rng, base), args.n // 4),
        ("episode_summary", lambda: episode_summary(params, 0.0), args.n),
        ("env reset", lambda: env.reset(), args.n // 20),
        ("stroke-end duties", lambda: stroke_end_opening_duties(params), 20),
    )
    for name, fn, n in rows:
        print(f"{name:18s} {best_us(fn, max(n, 1), args.repeats):10.1f} µs")


if __name__ == "__main__":
    main()
