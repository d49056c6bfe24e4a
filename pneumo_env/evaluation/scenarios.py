"""Scenarios: the driving case (nominal / randomised, several seeds), step tests, robustness.

Each returns plain rows (one dict per policy and run) that :mod:`.tables` formats.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from pneumo_env.evaluation.metrics import (
    max_relative_error,
    mean_relative_error,
    rms_error,
    step_response,
    window_slice,
)
from pneumo_env.evaluation.runner import (
    DEFAULT_STEPS,
    DRIVING_CASE_ID,
    Trajectory,
    policy_name,
    run_episode,
    run_step_test,
)
from pneumo_env.params import PlantParams

THESIS_WINDOWS_S = ((0.0, 40.0), (1260.0, 1360.0))
"""The time windows of Table 6.2 [s]."""
RANDOMIZED_ID = "PneumoDrivingCaseRandomized-v1"


def cycle_metrics(
    tr: Trajectory, windows: tuple[tuple[float, float], ...] = THESIS_WINDOWS_S
) -> dict[str, float]:
    """(4.1) over the cycle and each window, (4.2), RMS and openings (Tables 6.1-6.3).

    (4.1)/(4.2) divide by the maximum reference of the whole cycle (for a window too, so
    that windows are comparable with the cycle); samples from index 1 (after the first step).
    """
    r, y, t = tr.reference[1:], tr.position[1:], tr.time_s[1:]
    scale = float(np.max(np.abs(r))) or 1.0
    row: dict[str, float] = {
        "mean_rel_error_pct": 100 * mean_relative_error(r, y, scale),
        "max_rel_error_pct": 100 * max_relative_error(r, y, scale),
        "rms_error_pct": 100 * rms_error(r, y),
    }
    for lo, hi in windows:
        sl = window_slice(t, lo, hi)
        key = f"mean_rel_error_{lo:g}-{hi:g}s_pct"
        row[key] = 100 * mean_relative_error(r[sl], y[sl], scale) if sl.stop > sl.start else np.nan
    row["openings_supply"] = int(tr.supply_openings.sum())
    row["openings_exhaust"] = int(tr.exhaust_openings.sum())
    row["openings_total"] = row["openings_supply"] + row["openings_exhaust"]
    row["wall_time_s"] = tr.wall_time_s
    return row


def driving_case(
    policies: list[Any],
    *,
    seeds: tuple[int, ...] = (0,),
    randomized: bool = False,
    duration_s: float = 1800.0,
    progress: bool = True,
) -> tuple[list[dict[str, Any]], dict[str, list[Trajectory]]]:
    """Every policy on the driving case for every seed; rows and the trajectories."""
    env_id = RANDOMIZED_ID if randomized else DRIVING_CASE_ID
    n = round(duration_s / 0.02)
    rows, trajectories = [], {}
    for policy in policies:
        name = policy_name(policy)
        for seed in seeds:
            tr = run_episode(policy, env_id, seed=seed, n_steps=n, progress=progress)
            trajectories.setdefault(name, []).append(tr)
            rows.append({"policy": name, "seed": seed, "plant": "randomised" if randomized
                         else "nominal", **cycle_metrics(tr)})  # fmt: skip
    return rows, trajectories


def step_tests(
    policies: list[Any],
    steps: tuple[tuple[float, float], ...] = DEFAULT_STEPS,
    *,
    hold_s: float = 3.0,
    band: float = 0.02,
) -> tuple[list[dict[str, Any]], dict[str, list[Trajectory]]]:
    """Step responses: settling time (band ``band``), overshoot, steady-state error."""
    rows, trajectories = [], {}
    for policy in policies:
        name = policy_name(policy)
        for start, target in steps:
            tr = run_step_test(policy, start, target, hold_s=hold_s)
            trajectories.setdefault(name, []).append(tr)
            m = step_response(tr.time_s, tr.position, start, target, band=band)
            rows.append({
                "policy": name, "start": start, "target": target, **m,
                "openings_total": int(tr.supply_openings.sum() + tr.exhaust_openings.sum()),
            })  # fmt: skip
    return rows, trajectories


def robustness_variants(base: PlantParams | None = None) -> list[tuple[str, str, PlantParams]]:
    """(factor, label, params): coil temperature, free-wheel diode, valve spread."""
    b = base or PlantParams()

    def valves(**changes: Any) -> PlantParams:
        return b.replace(
            supply=dataclasses.replace(b.supply, **changes),
            exhaust=dataclasses.replace(b.exhaust, **changes),
        )

    out = [("coil temperature", f"{c:g} °C", valves(coil_temperature_k=273.15 + c))
           for c in (-20.0, 27.0, 60.0, 100.0, 120.0)]  # fmt: skip
    out += [("off phase", "clamp (nominal)", b), ("off phase", "diode", valves(off_phase="diode"))]
    for s in (-0.1, 0.0, 0.1):
        out.append(("valve spread", f"C_d, F_pld {s:+.0%}", valves(
            discharge_coefficient=b.supply.discharge_coefficient * (1 + s),
            spring_preload_n=b.supply.spring_preload_n * (1 + s))))  # fmt: skip
    return out


def robustness(
    policies: list[Any], *, duration_s: float = 300.0, progress: bool = False
) -> list[dict[str, Any]]:
    """Each policy on the first ``duration_s`` of the driving case for every plant variant."""
    rows = []
    n = round(duration_s / 0.02)
    for factor, label, params in robustness_variants():
        for policy in policies:
            tr = run_episode(policy, DRIVING_CASE_ID, n_steps=n, env_kwargs={"params": params},
                             progress=progress)  # fmt: skip
            m = cycle_metrics(tr, windows=())
            rows.append({"factor": factor, "variant": label, "policy": policy_name(policy),
                         "mean_rel_error_pct": m["mean_rel_error_pct"],
                         "openings_total": m["openings_total"]})  # fmt: skip
    return rows
