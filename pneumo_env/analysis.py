"""Measurements on the plant that reproduce the thesis's chapter-5 experiments.

Each function runs the plant the way the thesis ran its bench or its model and
returns the measured figure; the tests assert them against the thesis and the
demo prints them.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.plant import Plant, rest_state

VALVES = ("supply", "exhaust")


def _valve_index(valve: str) -> int:
    if valve not in VALVES:
        raise ValueError(f"valve={valve!r} must be one of {VALVES}")
    return VALVES.index(valve)


def fixed_pressure_plant(params: PlantParams, pressure_pa: float) -> Plant:
    """A plant whose cylinder pressure cannot change: an effectively infinite volume.

    The piston is held at x = 0 by a huge static friction; the valves see the
    given pressure on the cylinder port, as on a bench with a large reservoir.
    """
    cyl = dataclasses.replace(
        params.cylinder,
        dead_volume_m3=1e6,
        spring_preload_n=0.0,
        static_friction_n=1e9,
        coulomb_friction_n=0.0,
    )
    plant = Plant(params.replace(cylinder=cyl, thermal_model=False))
    plant.reset(rest_state(plant.params, 0.0, pressure_pa))
    return plant


def openings_per_period(
    params: PlantParams, valve: str, duty: float, pressure_pa: float, periods: int = 8
) -> float:
    """Mean openings per period of one valve at a fixed cylinder pressure, after settling."""
    k = _valve_index(valve)
    plant = fixed_pressure_plant(params, pressure_pa)
    duties = (duty, 0.0) if k == 0 else (0.0, duty)
    plant.step(*duties)
    n = 0
    for _ in range(periods):
        n += int(plant.step(*duties).openings[k])
    return n / periods


def _bisect(lo: float, hi: float, tol: float, goes_high) -> tuple[float, float]:
    """Bracket [lo, hi] of the duty where ``goes_high(duty)`` switches, narrowed to ``tol``.

    ``goes_high(mid)`` True moves the upper end down to ``mid``, False the lower end up.
    """
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if goes_high(mid):
            hi = mid
        else:
            lo = mid
    return lo, hi


def opening_duty(
    params: PlantParams,
    valve: str,
    pressure_pa: float,
    tol: float = 0.0025,
    lift_fraction: float | None = None,
) -> float:
    """Smallest duty at which the valve opens once per period (5.1, Figure 5.2), by bisection.

    Args:
        lift_fraction: the lift [fraction of the plunger stroke] that counts as open; default
            the parameters' ``open_threshold_fraction`` (5 %: the plunger has left its seat).
            0.9 asks for a plunger that reaches 90 % of its stroke (the bench saw flow, which
            needs lift, not just a plunger off its seat).
    """
    if lift_fraction is not None:
        params = params.replace(
            supply=dataclasses.replace(params.supply, open_threshold_fraction=lift_fraction),
            exhaust=dataclasses.replace(params.exhaust, open_threshold_fraction=lift_fraction),
        )
    _, hi = _bisect(
        0.0,
        1.0,
        tol,
        lambda d: openings_per_period(params, valve, d, pressure_pa, periods=2) >= 1.0,
    )
    return hi


def reclose_limit_duty(
    params: PlantParams, valve: str, pressure_pa: float, tol: float = 0.0025
) -> float:
    """Duty above which the plunger no longer re-seats between periods (5.1), by bisection.

    Between the opening duty and this limit every period gives one opening;
    above it the valve stays open and the periods give none.
    """
    start = opening_duty(params, valve, pressure_pa)
    lo, _ = _bisect(
        start,
        1.0,
        tol,
        lambda d: openings_per_period(params, valve, d, pressure_pa, periods=4) < 1.0,
    )
    return lo


def fill_then_vent(
    params: PlantParams, duty: float = 0.5, fill_periods: int = 25, vent_periods: int = 40
) -> dict[str, np.ndarray]:
    """The experiment of Figure 5.6: constant duty on the supply valve, then on the exhaust.

    Returns per-period arrays: time, piston position, pressure and openings of each valve,
    plus ``openings_before_motion``: exhaust openings until the piston first moves.
    """
    plant = Plant(params)
    t, x, pr, op = [0.0], [plant.piston_position_m], [plant.pressure_pa], [(0, 0)]
    for k in range(fill_periods + vent_periods):
        duties = (duty, 0.0) if k < fill_periods else (0.0, duty)
        r = plant.step(*duties)
        t.append(plant.time_s)
        x.append(plant.piston_position_m)
        pr.append(plant.pressure_pa)
        op.append(tuple(int(v) for v in r.openings))
    x_arr = np.array(x)
    op_arr = np.array(op)
    start = fill_periods + 1
    x_full = x_arr[fill_periods]
    moved = np.nonzero(x_arr[start:] < x_full - 1e-6)[0]
    first = start + int(moved[0]) if moved.size else len(x_arr)
    before = int(op_arr[start:first, 1].sum()) + (
        int(op_arr[first, 1]) if first < len(x_arr) else 0
    )
    return {
        "t_s": np.array(t),
        "position_m": x_arr,
        "pressure_pa": np.array(pr),
        "openings": op_arr,
        "openings_before_motion": before,
        "periods_before_motion": first - fill_periods,
    }


def pulse_steps(
    params: PlantParams,
    valve: str,
    duty: float,
    n_pulses: int,
    pause_periods: int = 15,
    start_position_m: float | None = None,
) -> np.ndarray:
    """Figure 5.7: single pulses separated by pauses; returns the position after each pause [m]."""
    k = _valve_index(valve)
    plant = Plant(params)
    if start_position_m is not None:
        plant.reset(position_m=start_position_m)
    duties = (duty, 0.0) if k == 0 else (0.0, duty)
    positions = [plant.piston_position_m]
    for _ in range(n_pulses):
        plant.step(*duties)
        for _ in range(pause_periods):
            plant.step(0.0, 0.0)
        positions.append(plant.piston_position_m)
    return np.array(positions)


def open_time_after_edge(params: PlantParams, valve: str, duty: float, pressure_pa: float) -> float:
    """Time [s] the plunger stays above its open threshold after the falling PWM edge (5.7)."""
    k = _valve_index(valve)
    plant = fixed_pressure_plant(params, pressure_pa)
    duties = (duty, 0.0) if k == 0 else (0.0, duty)
    plant.step(*duties)
    tr = plant.step(*duties, trace=True).trace
    lift = tr[:, 1 + (L.X_SUP if k == 0 else L.X_EXH)]
    thr = params.supply.open_threshold_fraction * (
        params.supply.stroke_m if k == 0 else params.exhaust.stroke_m
    )
    edge = duty * params.period_s
    after = (tr[:, 0] > edge) & (lift >= thr)
    return float(tr[after, 0].max() - edge) if after.any() else 0.0


def pressure_when_piston_leaves_x0(params: PlantParams, duty: float = 0.3) -> float:
    """Cylinder pressure [Pa] at the last substep before the piston leaves x = 0 (5.5).

    Starts vented (P = P_atm) at x = 0 and pulses the supply valve.
    """
    plant = Plant(params)
    plant.reset(rest_state(params, 0.0, params.atmospheric_pressure_pa))
    for _ in range(50):
        tr = plant.step(duty, 0.0, trace=True).trace
        moving = np.nonzero(tr[:, 1 + L.X_CYL] > 0.0)[0]
        if moving.size:
            return float(tr[moving[0] - 1, 1 + L.P_CYL])
    raise RuntimeError("the piston never left x = 0 within 50 periods")


def opens_within(
    params: PlantParams, valve: str, duty: float, pressure_pa: float, periods: int = 4
) -> bool:
    """True if the seated valve, coil dead, opens within ``periods`` periods at a fixed pressure.

    Unlike :func:`openings_per_period` this is monotone in the duty: a valve held open above
    its re-close limit (5.1) still counts, so it can be bisected at any pressure.
    """
    k = _valve_index(valve)
    plant = fixed_pressure_plant(params, pressure_pa)
    duties = (duty, 0.0) if k == 0 else (0.0, duty)
    return any(plant.step(*duties).openings[k] > 0 for _ in range(periods))


def first_opening_duty(
    params: PlantParams, valve: str, pressure_pa: float, periods: int = 4, tol: float = 0.0025
) -> float:
    """Smallest duty at which the valve opens within ``periods`` periods; NaN if not at 100 %."""
    if not opens_within(params, valve, 1.0, pressure_pa, periods):
        return float("nan")
    _, hi = _bisect(0.0, 1.0, tol, lambda d: opens_within(params, valve, d, pressure_pa, periods))
    return hi


@dataclasses.dataclass(frozen=True, slots=True)
class StrokeEndDuties:
    """Opening duties at the worst-case rest pressure at each end of the stroke.

    The pressures are P_eq(x) ± F_s/A_cyl with P_eq(x) = P_atm + (F_cylpld + k_cyl·x)/A_cyl:
    (2.23) at rest with the static friction F_s of (2.24) against the move. The supply valve
    must open at the top of that band to move the piston up, the exhaust at its bottom to move
    it down. A duty is NaN where the valve does not open within 4 periods even at 100 % duty, or
    where the pressure lies outside (P_atm, P_sup) so the valve could not move the piston.
    """

    supply_retracted: float
    """[-] supply valve at x = 0, P = P_eq(0) + F_s/A_cyl: lifting the piston off its stop."""
    supply_extended: float
    """[-] supply valve at x = x_cyl,max, P = P_eq(x_max) + F_s/A_cyl: reaching full stroke."""
    exhaust_retracted: float
    """[-] exhaust valve at x = 0, P = P_eq(0) − F_s/A_cyl: venting onto the x = 0 stop."""
    exhaust_extended: float
    """[-] exhaust valve at x = x_cyl,max, P = P_eq(x_max) − F_s/A_cyl: leaving full stroke."""
    pressures_pa: tuple[float, float, float, float]
    """[Pa] absolute, the four pressures above in the same order."""


def stroke_end_opening_duties(params: PlantParams, tol: float = 0.0025) -> StrokeEndDuties:
    """Simulated :class:`StrokeEndDuties` of ``params`` (each duty bisected to ``tol``)."""
    c = params.cylinder
    p_atm, p_sup = params.atmospheric_pressure_pa, params.supply_pressure_pa
    friction = c.static_friction_n / c.piston_area_m2
    duties, pressures = [], []
    for valve, x, sign in (
        ("supply", 0.0, 1.0),
        ("supply", c.stroke_m, 1.0),
        ("exhaust", 0.0, -1.0),
        ("exhaust", c.stroke_m, -1.0),
    ):
        balance = p_atm + (c.spring_preload_n + c.spring_rate_n_per_m * x) / c.piston_area_m2
        pressure = balance + sign * friction
        pressures.append(pressure)
        inside = p_atm < pressure < p_sup
        duties.append(first_opening_duty(params, valve, pressure, tol=tol) if inside else math.nan)
    return StrokeEndDuties(*duties, pressures_pa=tuple(pressures))
