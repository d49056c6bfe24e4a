"""Feasibility analysis: the closed form against the plant's kernels and its simulation.

Every test runs on both nominal sets (``plant_set``: today's and the v1 candidate).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from pneumo_env import analysis as A
from pneumo_env.feasibility import (
    REQUIRED_POSITION_RANGE,
    assess,
    holding_pressure_difference_pa,
    opening_pressure_difference_pa,
)
from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.physics.cylinder import external_force, piston_held
from pneumo_env.physics.layout import FLYING, OPEN, SEATED
from pneumo_env.physics.rhs import valve_mode
from pneumo_env.plant import Plant, rest_state

DP_TOL_PA = 1e3
"""Tolerance [Pa] (0.01 bar) of the closed-form opening pressure difference against the plant."""


def hot_valve(
    params: PlantParams,
    valve: str,
    resistance_ohm: float = 155.0,
    temperature_c: float = 110.0,
    preload_factor: float = 1.12,
) -> PlantParams:
    """The issue's example: a 110 °C coil (R_0 spread so R_c = 155 Ω), free-wheel diode,
    +12 % spring preload, on ``valve``."""
    v = getattr(params, valve)
    t_k = temperature_c + 273.15
    r_0 = resistance_ohm / (1.0 + v.resistance_temp_coeff_per_k * (t_k - v.reference_temperature_k))
    hot = dataclasses.replace(
        v,
        coil_temperature_k=t_k,
        coil_resistance_ohm=r_0,
        off_phase="diode",
        spring_preload_n=v.spring_preload_n * preload_factor,
    )
    return params.replace(**{valve: hot})


def rest_pressure(params: PlantParams, x_m: float) -> float:
    """P_eq(x) of (2.23) at rest without friction [Pa]."""
    c = params.cylinder
    return (
        params.atmospheric_pressure_pa
        + (c.spring_preload_n + c.spring_rate_n_per_m * x_m) / c.piston_area_m2
    )


def test_nominal_is_feasible(plant_set: PlantParams) -> None:
    f = assess(plant_set)
    assert f.feasible
    assert (f.position_low, f.position_high) == (0.0, 1.0)
    assert f.pressure_low_pa == plant_set.atmospheric_pressure_pa
    assert f.pressure_high_pa == plant_set.supply_pressure_pa
    # cold coils lift against any port pressure difference (2.13)-(2.15)
    assert f.supply_opening_pressure_difference_pa < 0.0
    assert f.exhaust_opening_pressure_difference_pa < 0.0
    assert f.required_position_range == REQUIRED_POSITION_RANGE


def test_issue_example_numbers(plant_set_named) -> None:
    """Today's set, by hand from (2.13)-(2.15) and (2.23)-(2.24) (tolerance 0.5 %).

    R_c = 155 Ω: i = 28/155 = 0.1806 A, F_M = μ0·A_p·N²·i²/(2x_0²) = 4.610 N against
    F_pld = 1.12·4.6 = 5.152 N, so ΔP_open = 0.542 N / 3.1416e-6 m² = 1.727 bar and
    P_lo = 2.740 bar absolute (the issue's "about 2.5 bar"); a piston at rest below
    x_lo = (ΔP_open·A_cyl − F_cylpld + F_s)/k_cyl = 6.85 mm = 0.228 of the stroke may be
    trapped (the issue's "10-30 %").
    """
    f = assess(hot_valve(plant_set_named("v0"), "exhaust"))
    assert not f.feasible
    assert f.exhaust_opening_pressure_difference_pa == pytest.approx(1.727e5, rel=5e-3)
    assert f.pressure_low_pa == pytest.approx(2.740e5, rel=5e-3)
    assert f.position_low == pytest.approx(0.228, rel=5e-3)
    assert f.position_high == 1.0


def test_issue_example_is_infeasible(plant_set: PlantParams) -> None:
    params = hot_valve(plant_set, "exhaust")
    f = assess(params)
    assert not f.feasible
    assert f.exhaust_opening_pressure_difference_pa > 0.0
    assert f.exhaust_holding_pressure_difference_pa < f.exhaust_opening_pressure_difference_pa
    assert f.pressure_low_pa == pytest.approx(
        params.atmospheric_pressure_pa + f.exhaust_opening_pressure_difference_pa, rel=1e-12
    )
    assert REQUIRED_POSITION_RANGE[0] < f.position_low < f.position_high == 1.0


def test_reachable_range_agrees_with_the_kernels(plant_set: PlantParams) -> None:
    """P_lo is where the plant's own valve_mode switches; x_lo where piston_held switches."""
    params = hot_valve(plant_set, "exhaust")
    f = assess(params)
    p = params.to_array()
    y = rest_state(params, 0.0, f.pressure_low_pa)
    y[L.I_EXH] = params.pwm_voltage_v / params.exhaust.coil_resistance_at_temperature_ohm
    for dp, mode in ((-DP_TOL_PA, SEATED), (DP_TOL_PA, FLYING)):
        y[L.P_CYL] = f.pressure_low_pa + dp
        assert valve_mode(y, p, 1) == mode
    x_lo = f.position_low * params.cylinder.stroke_m
    dx = 1e-3 * params.cylinder.stroke_m
    for x, held in ((x_lo - dx, True), (x_lo + dx, False)):
        assert piston_held(p, x, external_force(p, x, f.pressure_low_pa)) == held


def test_piston_below_position_low_is_trapped(plant_set: PlantParams) -> None:
    """At rest 1 % of stroke below x_lo with P < P_lo, 100 % exhaust duty changes nothing."""
    params = hot_valve(plant_set, "exhaust")
    f = assess(params)
    x = (f.position_low - 0.01) * params.cylinder.stroke_m
    plant = Plant(params)
    plant.reset(rest_state(params, x, f.pressure_low_pa - DP_TOL_PA))
    before = plant.state.copy()
    openings = sum(int(plant.step(0.0, 1.0).openings[1]) for _ in range(25))
    assert openings == 0
    assert plant.state[L.X_CYL] == before[L.X_CYL]
    assert plant.state[L.P_CYL] == before[L.P_CYL]


def test_piston_above_position_low_vents_to_zero(plant_set: PlantParams) -> None:
    """At rest 1 % above x_lo at its lowest holding pressure, 100 % exhaust reaches x = 0."""
    params = hot_valve(plant_set, "exhaust")
    f = assess(params)
    c = params.cylinder
    x = (f.position_low + 0.01) * c.stroke_m
    pressure = rest_pressure(params, x) - c.static_friction_n / c.piston_area_m2 + DP_TOL_PA
    assert pressure > f.pressure_low_pa
    plant = Plant(params)
    plant.reset(rest_state(params, x, pressure))
    openings = sum(int(plant.step(0.0, 1.0).openings[1]) for _ in range(100))
    assert openings >= 1
    assert plant.state[L.X_CYL] == 0.0


@pytest.mark.parametrize("valve", ["supply", "exhaust"])
def test_opening_pressure_difference_agrees_with_simulation(
    plant_set: PlantParams, valve: str
) -> None:
    """Within DP_TOL_PA above ΔP_open the valve opens at 100 % duty (5 periods), below not."""
    params = hot_valve(plant_set, valve)
    dp_open = opening_pressure_difference_pa(params, getattr(params, valve))
    p_atm, p_sup = params.atmospheric_pressure_pa, params.supply_pressure_pa
    assert 0.0 < dp_open < p_sup - p_atm - 2 * DP_TOL_PA
    for dp, opens in ((dp_open + DP_TOL_PA, True), (dp_open - DP_TOL_PA, False)):
        pressure = p_sup - dp if valve == "supply" else p_atm + dp
        assert A.opens_within(params, valve, 1.0, pressure, periods=5) == opens


@pytest.mark.parametrize("valve", ["supply", "exhaust"])
def test_holding_pressure_difference_agrees_with_the_kernel(
    plant_set: PlantParams, valve: str
) -> None:
    """An open plunger at 100 % duty stays on its stop above ΔP_hold (valve_mode OPEN).

    The nominal ΔP_hold is far below zero; a plunger spring stiff enough to put it at 2 bar
    (k_p from (2.15) on the open stop) makes it testable inside the pressure range.
    """
    k = ("supply", "exhaust").index(valve)
    v = getattr(plant_set, valve)
    current = plant_set.pwm_voltage_v / v.coil_resistance_at_temperature_ohm
    magnetic = v.magnetic_constant * current**2 / (v.air_gap_m - v.stroke_m) ** 2
    k_p = (v.orifice_area_m2 * 2.0e5 + magnetic - v.spring_preload_n) / v.stroke_m
    params = plant_set.replace(**{valve: dataclasses.replace(v, spring_rate_n_per_m=k_p)})
    dp_hold = holding_pressure_difference_pa(params, getattr(params, valve))
    p_atm, p_sup = params.atmospheric_pressure_pa, params.supply_pressure_pa
    assert 0.0 < dp_hold < p_sup - p_atm - 2 * DP_TOL_PA
    p = params.to_array()
    y = rest_state(params, 0.0, p_atm + 1.0)
    y[L.VALVE_CURRENT[k]] = (
        params.pwm_voltage_v / getattr(params, valve).coil_resistance_at_temperature_ohm
    )
    y[L.VALVE_LIFT[k]] = getattr(params, valve).stroke_m
    for dp, mode in ((dp_hold + DP_TOL_PA, OPEN), (dp_hold - DP_TOL_PA, FLYING)):
        y[L.P_CYL] = p_sup - dp if valve == "supply" else p_atm + dp
        assert valve_mode(y, p, k) == mode
    f = assess(params)  # here ΔP_hold > ΔP_open: the range is set by holding
    if valve == "supply":
        assert f.pressure_high_pa == pytest.approx(p_sup - dp_hold, rel=1e-12)
    else:
        assert f.pressure_low_pa == pytest.approx(p_atm + dp_hold, rel=1e-12)


def test_position_high_is_conservative(plant_set: PlantParams) -> None:
    """A supply pressure that leaves x_hi = 0.97: 100 % supply duty stops the piston between
    x_hi and x_hi + (F_s − F_c)/k_cyl (sliding friction is the lower Coulomb force)."""
    c = plant_set.cylinder
    target = 0.97
    p_sup = rest_pressure(plant_set, target * c.stroke_m) + c.static_friction_n / c.piston_area_m2
    params = plant_set.replace(supply_pressure_pa=p_sup)
    f = assess(params)
    assert f.position_high == pytest.approx(target, rel=1e-9)
    assert assess(params, (0.0, 0.95)).feasible
    assert not assess(params, (0.0, 1.0)).feasible
    plant = Plant(params, position_m=0.5 * c.stroke_m)
    for _ in range(150):
        plant.step(1.0, 0.0)
    slack = (c.static_friction_n - c.coulomb_friction_n) / c.spring_rate_n_per_m / c.stroke_m
    x = plant.piston_position_m / c.stroke_m
    assert f.position_high - 1e-3 <= x <= f.position_high + slack + 1e-3


@pytest.mark.parametrize("required", [(0.5, 0.2), (-0.1, 0.9), (0.0, 1.1), "ab", None])
def test_bad_required_range_raises(required) -> None:
    with pytest.raises(ValueError, match="required_position_range"):
        assess(PlantParams(), required)


def test_stroke_end_duties(plant_set: PlantParams) -> None:
    """6.6.1 trend on the nominal set; the hot exhaust does not open at the x = 0 end."""
    d = assess(plant_set, simulate=True).opening_duties
    assert d is not None
    duties = (d.supply_retracted, d.supply_extended, d.exhaust_retracted, d.exhaust_extended)
    assert all(0.05 < u < 0.6 for u in duties), duties
    assert d.supply_extended > d.supply_retracted
    assert d.exhaust_retracted > d.exhaust_extended
    hot = hot_valve(plant_set, "exhaust")
    f = assess(hot, simulate=True)
    assert d.pressures_pa[2] < f.pressure_low_pa < d.pressures_pa[3]
    assert np.isnan(f.opening_duties.exhaust_retracted)
    assert f.opening_duties.exhaust_extended > d.exhaust_extended
    assert f.opening_duties.supply_retracted == d.supply_retracted


def test_first_opening_duty_matches_opening_duty(plant_set: PlantParams) -> None:
    """Where the valve re-closes every period, both bisections give the same duty."""
    for valve, pressure in (("supply", 2.5e5), ("exhaust", 5.0e5)):
        assert A.first_opening_duty(plant_set, valve, pressure) == A.opening_duty(
            plant_set, valve, pressure
        )
