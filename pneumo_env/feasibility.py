"""Can a controller steer this plant? Closed-form reachable ranges at 100 % duty.

Domain randomisation can draw a plant whose valves cannot open where the controller needs
them: a hot exhaust coil (high R_c by (5.1), so little current) with a strong spring cannot
lift its plunger at low cylinder pressure, and a piston that comes to rest low in the stroke
then cannot be vented to x = 0. :func:`assess` finds that in closed form (a few µs; it runs at
every reset of a randomised env); :func:`pneumo_env.analysis.stroke_end_opening_duties` adds
the opening duties by simulation.

The analysis, step by step (docs/feasibility.md has the derivation):

1. **Opening.** A seated plunger (x_p = 0, ẋ_p = 0) lifts when the right-hand side of (2.15)
   is positive: K·i²/x_0² + A_o·ΔP − F_pld > 0, with K = μ0·A_p·N²/2 of (2.13) and
   A_o = π(d_o/2)² of (2.14). The most current 100 % duty gives is the steady i = V/R_c of
   (2.28b) (di/dt = 0), so the valve can open only above
   ΔP_open = (F_pld − K·(V/R_c)²/x_0²)/A_o. ΔP is P_sup − P_cyl for the supply valve (2.28d)
   and P_cyl − P_atm for the exhaust (2.29d).
2. **Holding.** A plunger on its open stop (x_p = x_p,max) stays there while
   K·(V/R_c)²/(x_0 − x_p,max)² + A_o·ΔP − F_pld − k_p·x_p,max ≥ 0, i.e. above ΔP_hold; the
   gap closes as the plunger lifts, so ΔP_hold < ΔP_open for every realistic valve.
3. **Pressure range.** A rest state (valves seated) at cylinder pressure P can be vented if
   P > P_lo = P_atm + max(ΔP_open,exh, ΔP_hold,exh, 0) and filled if
   P < P_hi = P_sup − max(ΔP_open,sup, ΔP_hold,sup, 0): the valve opens and, at 100 % duty,
   stays open. Outside [P_lo, P_hi] a pressure can still be passed through while a valve is
   held open, but once that valve has re-seated it cannot reopen: the state is a one-way trap.
4. **Position range.** A piston at rest at x may hold any pressure in
   P_eq(x) ± F_s/A_cyl, P_eq(x) = P_atm + (F_cylpld + k_cyl·x)/A_cyl (the force balance
   (2.23) at v = 0 with the static friction F_s of (2.24) at its full value, the conservative
   choice: friction resists every move with all it can). It moves down for certain if
   P_eq(x) − F_s/A_cyl > P_lo, i.e. above
   x_lo = ((P_lo − P_atm)·A_cyl − F_cylpld + F_s)/k_cyl, and up for certain below
   x_hi = ((P_hi − P_atm)·A_cyl − F_cylpld − F_s)/k_cyl. Both are clipped to the end stops
   [0, x_cyl,max]: x_lo = 0 means every rest state can be vented onto the x = 0 stop, x_hi =
   x_cyl,max that every rest state can be filled onto the full-stroke stop. Momentum (a sliding
   piston overshooting the point where static friction could hold it, Coulomb friction being
   lower than F_s) can only carry the piston further, so the true range contains this one.
5. **Verdict.** The plant is *feasible* if [x_lo, x_hi] covers
   :data:`REQUIRED_POSITION_RANGE` of the stroke.

A plant that fails the verdict is not provably unsteerable: from a trapped rest state a
controller may first move the piston the wrong way (fill above P_lo), then hold the exhaust
open at 100 % duty down to ΔP_hold. No reference-following controller does that, which is why
such episodes show a piston stuck at 10-30 % of stroke with the reference at zero.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

from pneumo_env.params import PlantParams, ValveParams

if TYPE_CHECKING:
    from pneumo_env.analysis import StrokeEndDuties

REQUIRED_POSITION_RANGE: tuple[float, float] = (0.0, 0.95)
"""[fraction of stroke] the reachable position range must cover. Low end 0: the EGR valve's
"closed" is the most frequent reference (46 % of the time of the driving case, 10 % of the
levels of ``random_steps``) and it is exact, so the piston must reach the x = 0 stop from every
rest state. High end 0.95: the 99th percentile of the driving case (references above 0.95 occur
0.6 % of its time); ``random_steps`` levels are uniform in [0, 1], so a plant that stops short
of 0.95 misses at most 5 % of stroke on the 5 % of its levels above it. Requiring 1.0 would
reject every plant whose supply pressure, friction and spring together leave the last few
percent of stroke out of reach (see docs/feasibility.md for how many those are)."""


@dataclass(frozen=True, slots=True)
class Feasibility:
    """Reachable ranges of one plant at 100 % duty and the verdict (see the module docstring)."""

    supply_opening_pressure_difference_pa: float
    """ΔP_open,sup [Pa]: lowest P_sup − P_cyl at which the seated supply plunger lifts at
    100 % duty (steady i = V/R_c); negative: it lifts even against a reversed difference."""
    exhaust_opening_pressure_difference_pa: float
    """ΔP_open,exh [Pa]: lowest P_cyl − P_atm at which the seated exhaust plunger lifts."""
    supply_holding_pressure_difference_pa: float
    """ΔP_hold,sup [Pa]: lowest P_sup − P_cyl at which the open supply plunger stays on its
    open stop at 100 % duty."""
    exhaust_holding_pressure_difference_pa: float
    """ΔP_hold,exh [Pa]: same for the exhaust plunger, on P_cyl − P_atm."""
    pressure_low_pa: float
    """P_lo [Pa], absolute: lowest rest pressure from which the exhaust can still vent."""
    pressure_high_pa: float
    """P_hi [Pa], absolute: highest rest pressure from which the supply can still fill."""
    position_low: float
    """x_lo [fraction of stroke]: every rest state above it can be moved down by venting."""
    position_high: float
    """x_hi [fraction of stroke]: every rest state below it can be moved up by filling."""
    required_position_range: tuple[float, float]
    """[fraction of stroke] the verdict asks [position_low, position_high] to cover."""
    feasible: bool
    """position_low <= required low and position_high >= required high."""
    opening_duties: StrokeEndDuties | None = None
    """Simulated opening duties at both ends of the stroke (``assess(..., simulate=True)``)."""


def opening_pressure_difference_pa(plant: PlantParams, valve: ValveParams) -> float:
    """ΔP_open [Pa] of (2.13)-(2.15) at x_p = 0 with the steady current V/R_c of (2.28b)."""
    current = plant.pwm_voltage_v / valve.coil_resistance_at_temperature_ohm
    magnetic = valve.magnetic_constant * current * current / (valve.air_gap_m * valve.air_gap_m)
    return (valve.spring_preload_n - magnetic) / valve.orifice_area_m2


def holding_pressure_difference_pa(plant: PlantParams, valve: ValveParams) -> float:
    """ΔP_hold [Pa] of (2.13)-(2.15) at x_p = x_p,max with the steady current V/R_c."""
    current = plant.pwm_voltage_v / valve.coil_resistance_at_temperature_ohm
    gap = valve.air_gap_m - valve.stroke_m
    magnetic = valve.magnetic_constant * current * current / (gap * gap)
    spring = valve.spring_preload_n + valve.spring_rate_n_per_m * valve.stroke_m
    return (spring - magnetic) / valve.orifice_area_m2


def _rest_limit(force_at_zero_n: float, spring_rate: float, stroke: float) -> float:
    """Position [m] where force_at_zero − k·x changes sign, clipped to [0, stroke]."""
    if spring_rate > 0.0:
        x = force_at_zero_n / spring_rate
    else:  # no spring: the force does not depend on x, the piston goes all the way or not
        x = math.copysign(math.inf, force_at_zero_n) if force_at_zero_n != 0.0 else 0.0
    return min(max(x, 0.0), stroke)


def check_required_range(required: tuple[float, float]) -> tuple[float, float]:
    """``required`` as a float pair; raises ValueError unless 0 <= low <= high <= 1."""
    try:
        low, high = (float(v) for v in required)
    except (TypeError, ValueError):
        raise ValueError(
            f"required_position_range={required!r} must be a (low, high) pair"
        ) from None
    if not 0.0 <= low <= high <= 1.0:
        raise ValueError(
            f"required_position_range={required!r} needs 0 <= low <= high <= 1 "
            "(fractions of the stroke)"
        )
    return (low, high)


def assess(
    params: PlantParams,
    required_position_range: tuple[float, float] = REQUIRED_POSITION_RANGE,
    simulate: bool = False,
) -> Feasibility:
    """Reachable pressure and position ranges of ``params`` and the feasibility verdict.

    Args:
        params: the plant.
        required_position_range: (low, high) [fraction of stroke] the reachable range must
            cover for ``feasible``.
        simulate: also simulate the opening duties at both ends of the stroke (≈1 s of CPU;
            :func:`pneumo_env.analysis.stroke_end_opening_duties`).

    Returns:
        The :class:`Feasibility`; the closed-form part takes a few µs.

    Raises:
        ValueError: ``required_position_range`` is not 0 <= low <= high <= 1.
    """
    if required_position_range is not REQUIRED_POSITION_RANGE:  # the default needs no check
        required_position_range = check_required_range(required_position_range)
    p_atm = params.atmospheric_pressure_pa
    p_sup = params.supply_pressure_pa
    open_sup = opening_pressure_difference_pa(params, params.supply)
    open_exh = opening_pressure_difference_pa(params, params.exhaust)
    hold_sup = holding_pressure_difference_pa(params, params.supply)
    hold_exh = holding_pressure_difference_pa(params, params.exhaust)
    p_lo = min(p_atm + max(open_exh, hold_exh, 0.0), p_sup)
    p_hi = max(p_sup - max(open_sup, hold_sup, 0.0), p_atm)
    c = params.cylinder
    area, k, stroke = c.piston_area_m2, c.spring_rate_n_per_m, c.stroke_m
    # (2.23) at rest with |F_friction| = F_s of (2.24) against the move, clipped to the stops.
    x_lo = _rest_limit((p_lo - p_atm) * area - c.spring_preload_n + c.static_friction_n, k, stroke)
    x_hi = _rest_limit((p_hi - p_atm) * area - c.spring_preload_n - c.static_friction_n, k, stroke)
    low, high = x_lo / stroke, x_hi / stroke
    duties = None
    if simulate:
        from pneumo_env.analysis import stroke_end_opening_duties

        duties = stroke_end_opening_duties(params)
    return Feasibility(
        supply_opening_pressure_difference_pa=open_sup,
        exhaust_opening_pressure_difference_pa=open_exh,
        supply_holding_pressure_difference_pa=hold_sup,
        exhaust_holding_pressure_difference_pa=hold_exh,
        pressure_low_pa=p_lo,
        pressure_high_pa=p_hi,
        position_low=low,
        position_high=high,
        required_position_range=required_position_range,
        feasible=low <= required_position_range[0] and high >= required_position_range[1],
        opening_duties=duties,
    )
