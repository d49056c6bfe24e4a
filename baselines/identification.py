"""Identification of the feedforward curves of thesis 6.6.1 on the plant (or on bench data).

Procedure (anyone can run it: ``scripts/identify_feedforward.py``):

1. For each position x of a grid, start the piston at rest at x with the pressure that
   balances the spring (:func:`pneumo_env.plant.rest_state`).
2. Apply a constant duty d to one valve for ``periods`` PWM periods, then let it settle for
   ``settle_periods`` periods with both valves off.
3. The piston has *moved* if |Δx| > ``move_threshold`` (fraction of stroke).
4. Bisect on d in [0, 1] for the smallest duty that moves the piston (tolerance ``tol``).
5. Fit a polynomial f(x) of degree ``degree`` to the (x, d) pairs, by least squares.

On a bench, steps 1-4 are the measurement; pass the measured pairs to :func:`fit_curve`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pneumo_env.params import PlantParams
from pneumo_env.plant import Plant, rest_state

VALVES = ("supply", "exhaust")
DEFAULT_POSITIONS = tuple(np.round(np.linspace(0.05, 0.95, 19), 4).tolist())


@dataclass(frozen=True, slots=True)
class IdentificationSettings:
    """Knobs of the procedure."""

    periods: int = 3
    """PWM periods the trial duty is held [-]."""
    settle_periods: int = 5
    """Off periods before the displacement is read [-]."""
    move_threshold: float = 1e-3
    """|Δx| that counts as a move [fraction of stroke]."""
    tol: float = 0.0025
    """Bisection tolerance on the duty [-]."""
    degree: int = 2
    """Degree of the fitted polynomial [-]."""


def piston_moves(
    params: PlantParams, valve: str, position: float, duty: float, s: IdentificationSettings
) -> bool:
    """True if ``duty`` on ``valve`` for ``s.periods`` periods moves the piston from rest."""
    if valve not in VALVES:
        raise ValueError(f"valve={valve!r} must be one of {VALVES}")
    stroke = params.cylinder.stroke_m
    plant = Plant(params)
    plant.reset(rest_state(params, position * stroke))
    duties = (duty, 0.0) if valve == "supply" else (0.0, duty)
    for _ in range(s.periods):
        plant.step(*duties)
    for _ in range(s.settle_periods):
        plant.step(0.0, 0.0)
    return abs(plant.piston_position_m / stroke - position) > s.move_threshold


def smallest_moving_duty(
    params: PlantParams, valve: str, position: float, s: IdentificationSettings
) -> float:
    """Bisection for the smallest duty that moves the piston at ``position`` (1.0 if none)."""
    lo, hi = 0.0, 1.0
    if not piston_moves(params, valve, position, hi, s):
        return 1.0
    while hi - lo > s.tol:
        mid = 0.5 * (lo + hi)
        if piston_moves(params, valve, position, mid, s):
            hi = mid
        else:
            lo = mid
    return hi


def fit_curve(positions: np.ndarray, duties: np.ndarray, degree: int = 2) -> tuple[float, ...]:
    """Least-squares polynomial coefficients (c0, c1, …) of duty = Σ c_k·x^k."""
    coef = np.polynomial.polynomial.polyfit(np.asarray(positions), np.asarray(duties), degree)
    return tuple(float(c) for c in coef)


def evaluate_curve(coefficients: tuple[float, ...], position: float) -> float:
    """Σ c_k·x^k by Horner's rule (plain floats: called every PWM period)."""
    value = 0.0
    for c in reversed(coefficients):
        value = value * position + c
    return value


def identify_feedforward(
    params: PlantParams | None = None,
    positions: tuple[float, ...] = DEFAULT_POSITIONS,
    settings: IdentificationSettings | None = None,
) -> dict[str, object]:
    """Run the procedure for both valves.

    Returns:
        ``{"positions": [...], "supply_duty": [...], "exhaust_duty": [...],
        "supply_coefficients": (c0, …), "exhaust_coefficients": (c0, …)}``.
    """
    params = params or PlantParams()
    s = settings or IdentificationSettings()
    out: dict[str, object] = {"positions": list(positions)}
    for valve in VALVES:
        duties = [smallest_moving_duty(params, valve, x, s) for x in positions]
        out[f"{valve}_duty"] = duties
        out[f"{valve}_coefficients"] = fit_curve(np.array(positions), np.array(duties), s.degree)
    return out


def identify_resistance_sensitivity(
    params: PlantParams | None = None,
    hot_temperature_k: float = 373.15,
    positions: tuple[float, ...] = (0.2, 0.5, 0.8),
    settings: IdentificationSettings | None = None,
) -> dict[str, float]:
    """Change of the moving duty per unit change of R/R_0, per valve (Figure 5.4).

    The identification is repeated with both coils at ``hot_temperature_k``; the slope is
    mean(d_hot − d_nominal)/(R_hot/R_0 − 1).
    """
    import dataclasses

    params = params or PlantParams()
    s = settings or IdentificationSettings()
    hot = params.replace(
        supply=dataclasses.replace(params.supply, coil_temperature_k=hot_temperature_k),
        exhaust=dataclasses.replace(params.exhaust, coil_temperature_k=hot_temperature_k),
    )
    out = {}
    for valve in VALVES:
        vp, vh = getattr(params, valve), getattr(hot, valve)
        ratio = vh.coil_resistance_at_temperature_ohm / vp.coil_resistance_ohm
        nominal = [smallest_moving_duty(params, valve, x, s) for x in positions]
        warm = [smallest_moving_duty(hot, valve, x, s) for x in positions]
        out[f"{valve}_slope"] = float(np.mean(np.subtract(warm, nominal)) / (ratio - 1.0))
    return out
