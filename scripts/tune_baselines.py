"""Tune a classic controller on the nominal plant by seeded random search.

The tuning reference is a *different* synthetic driving case than the one evaluated
(``synthesize_driving_case(seed=1)``, first ``--duration`` s), so the tuned numbers are not
fitted to the evaluation cycle. Objective (lower is better):

    J = mean relative error (4.1) [%] + w · openings per second      (w = --opening-weight)

Usage::

    python scripts/tune_baselines.py pid --samples 80 --seed 0

writes ``baselines/configs/<controller>.yaml`` with the best config and a ``tuning:``
record (seed, samples, objective, score, reference).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from baselines import CONTROLLERS, make_config
from pneumo_env.evaluation.metrics import mean_relative_error
from pneumo_env.evaluation.runner import run_episode
from pneumo_env.files import atomic_write
from pneumo_env.references import synthesize_driving_case

CONFIG_DIR = Path(__file__).resolve().parent.parent / "baselines" / "configs"
"""The tuned configs: package data of ``baselines``, read by :func:`baselines.make_config`."""


def _integral(rng: np.random.Generator) -> dict[str, float]:
    tol = rng.uniform(0.002, 0.01)
    return {
        "tolerance": tol,
        "outer_limit": rng.uniform(max(0.02, 2 * tol), 0.12),
        "gain_supply": rng.uniform(0.0, 30.0),
        "gain_exhaust": rng.uniform(0.0, 30.0),
    }


def sample(name: str, rng: np.random.Generator) -> dict[str, Any]:
    """One random config (a mapping) for controller ``name``."""
    if name == "pid":
        return {
            "gain_supply": rng.uniform(1.0, 12.0),
            "gain_exhaust": rng.uniform(1.0, 14.0),
            "derivative_time_supply_s": rng.uniform(0.0, 0.06),
            "derivative_time_exhaust_s": rng.uniform(0.0, 0.06),
            "deadband": rng.uniform(0.0, 0.008),
            "integral": _integral(rng),
        }
    if name == "fuzzy_i":
        ez = rng.uniform(0.003, 0.02)
        pk = rng.uniform(ez, 0.04)
        um = rng.uniform(18.0, 40.0)
        return {
            "e_zero": ez,
            "e_medium": (ez / 2, pk, rng.uniform(pk + 0.005, 0.08)),
            "e_big": (pk, rng.uniform(pk + 0.01, 0.12)),
            "y_big": (rng.uniform(0.0, 0.6), 1.0),
            "u_zero": rng.uniform(2.0, 15.0),
            "u_medium": (um - 10, um, um + 10),
            "u_big": (rng.uniform(5.0, 30.0), rng.uniform(60.0, 80.0)),
            "exhaust_output_scale": rng.uniform(0.9, 1.25),
            "integral": _integral(rng),
        }
    base = {
        "feedforward_scale": rng.uniform(0.85, 1.05),
        "gain_supply": rng.uniform(0.5, 10.0),
        "gain_exhaust": rng.uniform(0.5, 10.0),
        "deadband": rng.uniform(0.001, 0.008),
    }
    if name in ("gain_scheduled", "resistance_feedforward"):
        base |= {
            "gain_slope_supply": rng.uniform(-1.5, 1.5),
            "gain_slope_exhaust": rng.uniform(-1.5, 1.5),
        }
    return base  # fmt: skip


FIXED = frozenset(
    (
        "supply_feedforward",
        "exhaust_feedforward",
        "resistance_slope_supply",
        "resistance_slope_exhaust",
        "map_errors",
        "map_positions",
        "e_range",
    )
)
"""Identified (not tuned) fields the local search leaves alone."""


def perturb(value: Any, rng: np.random.Generator, scale: float) -> Any:
    """Every float leaf times a factor uniform in [1 − scale, 1 + scale] (local search);
    a zero leaf moves by an additive uniform in [−scale, scale] instead."""
    if isinstance(value, dict):
        return {k: v if k in FIXED else perturb(v, rng, scale) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return type(value)(perturb(v, rng, scale) for v in value)
    if isinstance(value, float) and not isinstance(value, bool):
        if value == 0.0:
            return float(rng.uniform(-scale, scale))
        return value * float(rng.uniform(1.0 - scale, 1.0 + scale))
    return value


def score(name: str, config: Any, reference: np.ndarray, opening_weight: float) -> dict:
    policy = CONTROLLERS[name][0](config)
    tr = run_episode(
        policy,
        "PneumoDrivingCase-v1",
        n_steps=len(reference) - 1,
        env_kwargs=policy.env_kwargs,
        reset_options={"reference": reference},
    )
    mre = 100 * mean_relative_error(tr.reference[1:], tr.position[1:])
    rate = (tr.supply_openings.sum() + tr.exhaust_openings.sum()) / tr.time_s[-1]
    return {"objective": float(mre + opening_weight * rate), "mean_rel_error_pct": float(mre),
            "openings_per_s": float(rate)}  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("controller", choices=sorted(CONTROLLERS))
    p.add_argument("--samples", type=int, default=80)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--duration", type=float, default=600.0, help="tuning cycle length [s]")
    p.add_argument("--refine", type=int, default=0, help="local perturbations of the best")
    p.add_argument(
        "--slope-grid",
        type=float,
        nargs="*",
        default=None,
        help="gain_scheduled: try every (a_sup, a_exh) pair of these slopes",
    )
    p.add_argument("--start", type=Path, default=None, help="YAML config to start from")
    p.add_argument("--opening-weight", type=float, default=0.05)
    p.add_argument("--out", type=Path, default=None)
    args = p.parse_args(argv)
    _, ref = synthesize_driving_case(seed=1, duration_s=args.duration, dt=0.02)
    rng = np.random.default_rng(args.seed)
    start = {} if args.start is None else {
        k: v for k, v in yaml.safe_load(args.start.read_text()).items()
        if k not in ("tuning", "identification")}  # fmt: skip
    best_cfg = make_config(args.controller, start)
    best = score(args.controller, best_cfg, ref, args.opening_weight)
    print("default", best)
    for i in range(args.samples):
        try:
            cfg = make_config(args.controller, sample(args.controller, rng))
        except ValueError as exc:
            print(i, "invalid", exc)
            continue
        s = score(args.controller, cfg, ref, args.opening_weight)
        if s["objective"] < best["objective"]:
            best, best_cfg = s, cfg
            print(i, "best", s, flush=True)
    for a_sup in args.slope_grid or ():
        for a_exh in args.slope_grid:
            base = dataclasses.asdict(best_cfg)
            cfg = make_config(
                args.controller, base | {"gain_slope_supply": a_sup, "gain_slope_exhaust": a_exh}
            )
            s = score(args.controller, cfg, ref, args.opening_weight)
            if s["objective"] < best["objective"]:
                best, best_cfg = s, cfg
                print("slopes", a_sup, a_exh, "best", s, flush=True)
    for i in range(args.refine):
        scale = 0.2 * (1.0 - i / max(1, args.refine)) + 0.03
        try:
            cfg = make_config(args.controller, perturb(dataclasses.asdict(best_cfg), rng, scale))
        except ValueError:
            continue
        s = score(args.controller, cfg, ref, args.opening_weight)
        if s["objective"] < best["objective"]:
            best, best_cfg = s, cfg
            print("refine", i, "best", s, flush=True)
    data = dataclasses.asdict(best_cfg)
    data["tuning"] = {"script": "scripts/tune_baselines.py", "seed": args.seed,
                      "samples": args.samples, "refine": args.refine,
                      "slope_grid": args.slope_grid,
                      "start": str(args.start) if args.start else "defaults",
                      "opening_weight": args.opening_weight,
                      "reference": f"synthesize_driving_case(seed=1), first {args.duration:g} s",
                      **best}  # fmt: skip
    out = args.out or CONFIG_DIR / f"{args.controller}.yaml"
    with atomic_write(out) as fh:
        command = " ".join(["python scripts/tune_baselines.py", *(argv or sys.argv[1:])])
        fh.write(f"# Tuned {args.controller} on the nominal plant: {command}\n")
        yaml.safe_dump(_plain(data), fh, sort_keys=False)
    print("wrote", out, best)
    return 0


def _plain(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, (np.floating, float)):
        return round(float(value), 5)
    return value


if __name__ == "__main__":
    raise SystemExit(main())
