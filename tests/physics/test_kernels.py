"""Unit tests of the numba kernels against physics computed by hand in the test.

Thesis equations: coil (2.7)-(2.8), magnet (2.12)-(2.13), plunger (2.14)-(2.15),
orifice (2.16)-(2.22), piston and friction (2.23)-(2.24), pressure (2.27).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from pneumo_env.params import MU_0, CylinderParams, PlantParams, ValveParams
from pneumo_env.physics import layout as L
from pneumo_env.physics.cylinder import (
    external_force,
    gas_volume,
    piston_held,
    pressure_rate_isothermal,
    pressure_temperature_rates,
)
from pneumo_env.physics.integrator import N_TRACE_COLS, step_period
from pneumo_env.physics.valve import (
    coil_current_rate,
    magnetic_force,
    orifice_mass_flow,
    plunger_net_force,
    psi,
)
from pneumo_env.plant import Plant, rest_state

PP = PlantParams()
P = PP.to_array()
G = PP.heat_capacity_ratio
P_CR = (2.0 / (G + 1.0)) ** (G / (G - 1.0))  # (2.18)
PR_LIN = PP.psi_linear_above
BASES = (0, L.NV)


def psi_thesis(pr: float, g: float = G) -> float:
    """Ψ of (2.20), written out independently of the kernel (no linear part)."""
    if pr <= (2.0 / (g + 1.0)) ** (g / (g - 1.0)):
        return math.sqrt(g * (2.0 / (g + 1.0)) ** ((g + 1.0) / (g - 1.0)))
    return math.sqrt(2.0 * g / (g - 1.0) * (pr ** (2.0 / g) - pr ** ((g + 1.0) / g)))


def _step(y, p, ds, de):
    counts = np.zeros(2, dtype=np.int64)
    n = step_period(
        y, p, float(ds), float(de), counts, np.empty((0, N_TRACE_COLS)), np.zeros(1, np.int64)
    )
    assert n >= 0, f"step_period status {n}"
    return counts


# --------------------------------------------------------------------------------- Ψ (2.20)
def test_critical_ratio_is_0528():
    assert P[L.PC_PR_CRIT] == pytest.approx(0.528, abs=5e-4)  # thesis: P_cr = 0.528 for air


@pytest.mark.parametrize("pr", [0.0, 1e-6, 0.1, 0.3, 0.5, 0.528, P_CR])
def test_psi_choked_constant(pr):
    assert psi(P, pr) == pytest.approx(0.6847, abs=1e-4)
    assert psi(P, pr) == P[L.PC_PSI_CHOKED]


@pytest.mark.parametrize("pr", np.linspace(P_CR + 1e-6, PR_LIN - 1e-6, 17).tolist())
def test_psi_subsonic_matches_thesis_formula(pr):
    assert psi(P, pr) == pytest.approx(psi_thesis(pr), rel=1e-12)


def test_psi_continuous_at_critical_ratio():
    eps = 1e-9
    lo, hi = psi(P, P_CR - eps), psi(P, P_CR + eps)
    assert abs(hi - lo) < 1e-6
    assert psi_thesis(P_CR + eps) == pytest.approx(lo, abs=1e-6)


def test_psi_continuous_at_linearisation_point():
    eps = 1e-10
    below, at, above = psi(P, PR_LIN - eps), psi(P, PR_LIN), psi(P, PR_LIN + eps)
    exact = psi_thesis(PR_LIN)
    for v in (below, at, above):
        assert v == pytest.approx(exact, abs=1e-6)


def test_psi_linear_piece_reaches_zero_at_one():
    assert psi(P, 1.0) == 0.0
    assert psi(P, 1.0 + 1e-12) == 0.0
    # linear between the switch point and 1: midpoint is half the anchor value
    mid = 0.5 * (PR_LIN + 1.0)
    assert psi(P, mid) == pytest.approx(0.5 * psi_thesis(PR_LIN), rel=1e-9)
    # and its slope is finite, unlike (2.22)
    slope = (psi(P, 1.0 - 1e-9) - psi(P, 1.0)) / 1e-9
    assert slope == pytest.approx(psi_thesis(PR_LIN) / (1.0 - PR_LIN), rel=1e-5)


def test_psi_monotone_decreasing_above_critical():
    grid = np.concatenate(
        [
            np.linspace(P_CR + 1e-9, PR_LIN, 2000),
            np.linspace(PR_LIN, 1.0, 500)[1:],
        ]
    )
    vals = np.array([psi(P, float(x)) for x in grid])
    assert np.all(np.diff(vals) < 0.0)
    assert vals[0] <= P[L.PC_PSI_CHOKED] * (1 + 1e-14)  # the maximum of (2.20) is at P_cr
    assert vals[-1] == 0.0


@pytest.mark.parametrize("gamma", [1.3, 1.4, 1.67])
def test_psi_other_gamma(gamma):
    p = PlantParams(heat_capacity_ratio=gamma).to_array()
    pcr = (2.0 / (gamma + 1.0)) ** (gamma / (gamma - 1.0))
    assert psi(p, 0.5 * pcr) == pytest.approx(psi_thesis(0.5 * pcr, gamma), rel=1e-12)
    assert psi(p, 0.5 * (pcr + 0.99)) == pytest.approx(
        psi_thesis(0.5 * (pcr + 0.99), gamma), rel=1e-12
    )


# ------------------------------------------------------------------------ orifice (2.16)-(2.19)
@pytest.mark.parametrize("base", BASES)
@pytest.mark.parametrize(
    ("pa", "pb"), [(8.2e5, 2e5), (8.2e5, 7.9e5), (3e5, 1.013e5), (1.02e5, 1.013e5)]
)
@pytest.mark.parametrize("frac", [0.01, 0.5, 1.0])
def test_orifice_flow_antisymmetric(base, pa, pb, frac):
    x = frac * P[base + L.VP_X_MAX]
    t = PP.air_temperature_k
    fwd = orifice_mass_flow(P, base, x, pa, pb, t, t)
    rev = orifice_mass_flow(P, base, x, pb, pa, t, t)
    assert fwd > 0.0
    assert rev == -fwd


@pytest.mark.parametrize("base", BASES)
def test_orifice_flow_zero_at_zero_lift_and_equal_pressure(base):
    t = PP.air_temperature_k
    for x in (0.0, -1e-6):
        assert orifice_mass_flow(P, base, x, 8.2e5, 1e5, t, t) == 0.0
        assert orifice_mass_flow(P, base, x, 1e5, 8.2e5, t, t) == 0.0
    x = P[base + L.VP_X_MAX]
    assert orifice_mass_flow(P, base, x, 4e5, 4e5, t, t) == 0.0


def test_orifice_flow_matches_hand_computation():
    v = PP.supply
    x = 0.3 * v.stroke_m
    t = 300.0
    r = PP.gas_constant_j_per_kg_k
    pu, pd = 8.2e5, 2.0e5  # choked
    area = x * v.orifice_diameter_m * math.pi  # (2.16)
    expect = v.discharge_coefficient * area * pu / math.sqrt(r * t) * 0.684731  # (2.19)
    assert orifice_mass_flow(P, 0, x, pu, pd, t, 250.0) == pytest.approx(expect, rel=1e-5)
    pd = 6.0e5  # subsonic
    expect = v.discharge_coefficient * area * pu / math.sqrt(r * t) * psi_thesis(pd / pu)
    assert orifice_mass_flow(P, 0, x, pu, pd, t, 250.0) == pytest.approx(expect, rel=1e-12)


def test_orifice_flow_uses_upstream_temperature():
    x = 0.5 * PP.supply.stroke_m
    hot = orifice_mass_flow(P, 0, x, 8e5, 2e5, 400.0, 300.0)
    cold = orifice_mass_flow(P, 0, x, 8e5, 2e5, 300.0, 400.0)
    assert hot / cold == pytest.approx(math.sqrt(300.0 / 400.0), rel=1e-12)
    # reversed: port b is upstream, so t_b counts
    rev = orifice_mass_flow(P, 0, x, 2e5, 8e5, 300.0, 400.0)
    assert rev == -hot


def test_orifice_flow_linear_in_lift():
    t = PP.air_temperature_k
    x = PP.supply.stroke_m
    full = orifice_mass_flow(P, 0, x, 8e5, 3e5, t, t)
    assert orifice_mass_flow(P, 0, 0.25 * x, 8e5, 3e5, t, t) == pytest.approx(0.25 * full)


# ------------------------------------------------------------------------ magnet (2.12)-(2.13)
@pytest.mark.parametrize("k", [0, 1])
@pytest.mark.parametrize("i", [0.0, 0.05, 0.28, 1.0])
@pytest.mark.parametrize("frac", [0.0, 0.5, 1.0])
def test_magnetic_force_2_13(k, i, frac):
    pp = PlantParams(exhaust=ValveParams(turns=3000.0, pole_area_m2=5e-5))
    p = pp.to_array()
    v = (pp.supply, pp.exhaust)[k]
    x = frac * v.stroke_m
    expect = MU_0 * v.pole_area_m2 * v.turns**2 * i**2 / (2.0 * (v.air_gap_m - x) ** 2)
    assert magnetic_force(p, BASES[k], i, x) == pytest.approx(expect, rel=1e-12, abs=0.0)


def test_magnetic_force_even_in_current_and_grows_with_lift():
    x = 0.5 * PP.supply.stroke_m
    assert magnetic_force(P, 0, -0.2, x) == magnetic_force(P, 0, 0.2, x)
    assert magnetic_force(P, 0, 0.2, PP.supply.stroke_m) > magnetic_force(P, 0, 0.2, 0.0)


def test_plunger_net_force_2_15():
    v = PP.supply
    i, x, vel, dp = 0.2, 0.3 * v.stroke_m, 0.05, 5e5
    f_m = MU_0 * v.pole_area_m2 * v.turns**2 * i**2 / (2 * (v.air_gap_m - x) ** 2)
    f_prs = math.pi * (v.orifice_diameter_m / 2) ** 2 * dp  # (2.14)
    expect = (
        f_m + f_prs - v.spring_preload_n - v.spring_rate_n_per_m * x - v.damping_n_s_per_m * vel
    )
    assert plunger_net_force(P, 0, i, x, vel, dp) == pytest.approx(expect, rel=1e-12)


def test_unpowered_valve_stays_shut_at_full_pressure_difference():
    dp = PP.supply_pressure_pa - PP.atmospheric_pressure_pa
    for base in BASES:
        assert plunger_net_force(P, base, 0.0, 0.0, 0.0, dp) < 0.0


# ------------------------------------------------------------------------------- coil (2.8)
@pytest.mark.parametrize("base", BASES)
def test_coil_rate_zero_at_v_over_r(base):
    r = P[base + L.VP_R_COIL]
    for volt in (28.0, 12.0, -0.7):
        for x in (0.0, P[base + L.VP_X_MAX]):
            assert coil_current_rate(P, base, volt, volt / r, x, 0.0, False) == pytest.approx(
                0.0, abs=1e-12
            )


def test_coil_rate_hand_values():
    v = PP.supply
    r = v.coil_resistance_at_temperature_ohm
    x = 0.4 * v.stroke_m
    ind = v.inductance_h + v.inductance_slope_h_per_m * x  # (2.7)
    assert coil_current_rate(P, 0, 28.0, 0.1, x, 0.0, False) == pytest.approx(
        (28.0 - r * 0.1) / ind
    )
    # (2.8) drops i·dL/dt: the plunger velocity does not enter the thesis coil
    assert coil_current_rate(P, 0, 28.0, 0.1, x, 0.7, False) == coil_current_rate(
        P, 0, 28.0, 0.1, x, 0.0, False
    )
    assert coil_current_rate(P, 0, 28.0, 0.0, 0.0, 0.0, False) == pytest.approx(
        28.0 / v.inductance_h
    )
    assert coil_current_rate(P, 0, -30.0, 0.0, 0.0, 0.0, True) == 0.0  # blocked by diode/clamp


@pytest.mark.parametrize("temp", [250.0, 300.0, 400.0])
def test_seated_coil_settles_to_v_over_r(temp):
    """With a preload the magnet can never beat, the plunger stays seated and i -> U/R."""
    v = ValveParams(coil_temperature_k=temp, spring_preload_n=1e4)
    pp = PlantParams(supply=v, exhaust=v)
    p = pp.to_array()
    y = rest_state(pp)
    tau = v.inductance_h / v.coil_resistance_at_temperature_ohm
    n = int(math.ceil(40 * tau / pp.period_s))
    for _ in range(n):
        _step(y, p, 1.0, 1.0)
    i_inf = pp.pwm_voltage_v / v.coil_resistance_at_temperature_ohm
    assert y[L.I_SUP] == pytest.approx(i_inf, rel=1e-9)
    assert y[L.I_EXH] == pytest.approx(i_inf, rel=1e-9)
    assert y[L.X_SUP] == 0.0 and y[L.X_EXH] == 0.0
    # and decays back to zero, never below
    for _ in range(n):
        _step(y, p, 0.0, 0.0)
    assert 0.0 <= y[L.I_SUP] < 1e-9 * i_inf


@pytest.mark.parametrize("off_phase", ["diode", "clamp", "zero"])
@pytest.mark.parametrize("duty", [0.05, 0.3, 0.9])
def test_seated_coil_follows_exact_rl_charge(off_phase, duty):
    """One period of a seated coil: i = U/R·(1 − e^(−t·R/L)) on, then the off-phase decay
    towards V_off/R, stopped at zero by a diode or clamp (5.7) and not by the 0 V drive."""
    v = ValveParams(spring_preload_n=1e4, off_phase=off_phase)
    pp = PlantParams(supply=v)
    p = pp.to_array()
    y = rest_state(pp)
    _step(y, p, duty, 0.0)
    r = v.coil_resistance_at_temperature_ohm
    tau = v.inductance_h / r
    t_on = duty * pp.period_s
    i_on = pp.pwm_voltage_v / r * (1.0 - math.exp(-t_on / tau))
    v_off = v.off_voltage_v()
    t_off = pp.period_s - t_on
    i_end = v_off / r + (i_on - v_off / r) * math.exp(-t_off / tau)
    if off_phase != "zero":
        i_end = max(i_end, 0.0)
    assert y[L.I_SUP] >= 0.0
    assert y[L.I_SUP] == pytest.approx(i_end, rel=1e-6, abs=1e-12)
    assert y[L.X_SUP] == 0.0


def test_open_coil_settles_to_v_over_r():
    """Nominal valve at duty 1 opens and the current still reaches U/R at full lift."""
    pp = PlantParams()
    p = pp.to_array()
    y = rest_state(pp)
    for _ in range(10):
        _step(y, p, 1.0, 0.0)
    r = pp.supply.coil_resistance_at_temperature_ohm
    assert y[L.X_SUP] == pp.supply.stroke_m
    assert y[L.I_SUP] == pytest.approx(pp.pwm_voltage_v / r, rel=1e-6)


# ------------------------------------------------------------------------- pressure (2.27)
X_MID = 0.5 * PP.cylinder.stroke_m


@pytest.mark.parametrize("x", [0.0, X_MID, PP.cylinder.stroke_m])
def test_isothermal_pressure_rate_signs(x):
    pc = 3e5
    assert pressure_rate_isothermal(P, x, 0.0, pc, 1e-4) > 0.0  # inflow raises P
    assert pressure_rate_isothermal(P, x, 0.0, pc, -1e-4) < 0.0  # outflow lowers it
    assert pressure_rate_isothermal(P, x, 0.1, pc, 0.0) < 0.0  # extension lowers it
    assert pressure_rate_isothermal(P, x, -0.1, pc, 0.0) > 0.0  # retraction raises it
    assert pressure_rate_isothermal(P, x, 0.0, pc, 0.0) == 0.0


def test_isothermal_pressure_rate_hand_value():
    c = PP.cylinder
    x, v, pc, mdot = 0.01, 0.05, 4e5, 2e-4
    vol = c.dead_volume_m3 + x * c.piston_area_m2
    rt = PP.gas_constant_j_per_kg_k * PP.air_temperature_k
    expect = (rt * mdot - v * c.piston_area_m2 * pc) / vol  # (2.27)
    assert gas_volume(P, x) == pytest.approx(vol, rel=1e-15)
    assert pressure_rate_isothermal(P, x, v, pc, mdot) == pytest.approx(expect, rel=1e-12)


def test_thermal_pressure_rate_signs_and_adiabatic_limit():
    pp = PlantParams(thermal_model=True)
    p = pp.to_array()
    t = pp.air_temperature_k
    pc = 3e5
    x = X_MID
    dp_in, _ = pressure_temperature_rates(p, x, 0.0, pc, t, 1e-4 * t, 1e-4)
    dp_out, _ = pressure_temperature_rates(p, x, 0.0, pc, t, -1e-4 * t, -1e-4)
    dp_ext, dt_ext = pressure_temperature_rates(p, x, 0.1, pc, t, 0.0, 0.0)
    assert dp_in > 0.0 and dp_out < 0.0 and dp_ext < 0.0
    assert dt_ext < 0.0  # adiabatic expansion cools the gas
    # With the gas at wall temperature there is no heat flow: inflow at T_air gives
    # γ times the isothermal rate (adiabatic filling).
    iso = pressure_rate_isothermal(p, x, 0.0, pc, 1e-4)
    assert dp_in == pytest.approx(pp.heat_capacity_ratio * iso, rel=1e-12)
    # hot gas at rest cools towards the wall
    dp_hot, dt_hot = pressure_temperature_rates(p, x, 0.0, pc, t + 50.0, 0.0, 0.0)
    assert dp_hot < 0.0 and dt_hot < 0.0


# ------------------------------------------------------------------ piston and friction (2.24)
def test_external_force_2_23():
    c = PP.cylinder
    x, pc = 0.012, 5e5
    expect = (
        (pc - PP.atmospheric_pressure_pa) * c.piston_area_m2
        - c.spring_rate_n_per_m * x
        - c.spring_preload_n
    )
    assert external_force(P, x, pc) == pytest.approx(expect, rel=1e-12)


def test_piston_held_band_and_stops():
    fs = PP.cylinder.static_friction_n
    x_max = PP.cylinder.stroke_m
    assert piston_held(P, X_MID, 0.99 * fs) and piston_held(P, X_MID, -0.99 * fs)
    assert not piston_held(P, X_MID, 1.01 * fs) and not piston_held(P, X_MID, -1.01 * fs)
    assert piston_held(P, 0.0, -1e6)  # the bottom stop takes any inward force
    assert not piston_held(P, 0.0, 1.01 * fs)
    assert piston_held(P, x_max, 1e6)  # the end stop takes any outward force
    assert not piston_held(P, x_max, -1.01 * fs)


def _balance_pressure(pp: PlantParams, x: float) -> float:
    c = pp.cylinder
    return pp.atmospheric_pressure_pa + (c.spring_rate_n_per_m * x + c.spring_preload_n) / (
        c.piston_area_m2
    )


@pytest.mark.parametrize("thermal", [False, True])
@pytest.mark.parametrize("frac_of_fs", [-0.9, -0.5, 0.0, 0.5, 0.9])
@pytest.mark.parametrize("pos_frac", [0.25, 0.5, 0.75])
def test_held_piston_stays_exactly_still(thermal, frac_of_fs, pos_frac):
    """|F_e| < F_s after a pressure nudge: static friction (2.24) holds the piston bit for bit."""
    pp = PlantParams(thermal_model=thermal)
    p = pp.to_array()
    c = pp.cylinder
    x0 = pos_frac * c.stroke_m
    pc = _balance_pressure(pp, x0) + frac_of_fs * c.static_friction_n / c.piston_area_m2
    y = rest_state(pp, x0, pc)
    assert abs(external_force(p, x0, pc)) < c.static_friction_n
    for _ in range(10):
        _step(y, p, 0.0, 0.0)
        assert y[L.X_CYL] == x0  # identical to the bit
        assert y[L.V_CYL] == 0.0
        assert y[L.P_CYL] == pc  # valves shut, volume fixed, gas at wall temperature
    assert y[L.X_SUP] == 0.0 and y[L.X_EXH] == 0.0


@pytest.mark.parametrize("sign", [-1.0, 1.0])
def test_piston_breaks_away_beyond_static_friction(sign):
    """The converse, so the test above cannot pass vacuously: |F_e| > F_s moves the piston."""
    pp = PlantParams()
    p = pp.to_array()
    c = pp.cylinder
    x0 = 0.5 * c.stroke_m
    pc = _balance_pressure(pp, x0) + sign * 1.5 * c.static_friction_n / c.piston_area_m2
    y = rest_state(pp, x0, pc)
    _step(y, p, 0.0, 0.0)
    assert sign * (y[L.X_CYL] - x0) > 0.0
    # the piston moves toward the friction band and sticks again inside it
    for _ in range(20):
        _step(y, p, 0.0, 0.0)
    assert y[L.V_CYL] == 0.0
    assert abs(external_force(p, y[L.X_CYL], y[L.P_CYL])) <= c.static_friction_n * (1 + 1e-9)


def test_held_piston_plant_api():
    """Same through Plant: a nudge inside the band at mid stroke, zero duty, no motion."""
    pp = PlantParams(cylinder=CylinderParams(static_friction_n=60.0, coulomb_friction_n=40.0))
    plant = Plant(pp)
    c = pp.cylinder
    x0 = 0.4 * c.stroke_m
    pc = _balance_pressure(pp, x0) - 0.8 * c.static_friction_n / c.piston_area_m2
    plant.reset(rest_state(pp, x0, pc))
    for _ in range(5):
        plant.step(0.0, 0.0)
    assert plant.piston_position_m == x0
    assert plant.pressure_pa == pc


@pytest.mark.parametrize("sign", [-1.0, 1.0])
def test_closed_isothermal_volume_conserves_pv(sign):
    """Valves shut, isothermal (2.27) with ṁ = 0: d(P·V)/dt = 0 while the piston slides."""
    pp = PlantParams()
    p = pp.to_array()
    c = pp.cylinder
    x0 = 0.5 * c.stroke_m
    pc = _balance_pressure(pp, x0) + sign * 3.0 * c.static_friction_n / c.piston_area_m2
    y = rest_state(pp, x0, pc)
    pv0 = pc * gas_volume(p, x0)
    for _ in range(10):
        _step(y, p, 0.0, 0.0)
    assert sign * (y[L.X_CYL] - x0) > 1e-4  # it did move
    assert y[L.P_CYL] * gas_volume(p, y[L.X_CYL]) == pytest.approx(pv0, rel=1e-6)


@pytest.mark.parametrize("sign", [-1.0, 1.0])
def test_closed_adiabatic_volume_conserves_pv_gamma(sign):
    """Thermal model without wall heat flow, valves shut: P·V^γ and P·V/T are constant."""
    pp = PlantParams(thermal_model=True, cylinder=CylinderParams(heat_conductance_w_per_k=0.0))
    p = pp.to_array()
    c = pp.cylinder
    g = pp.heat_capacity_ratio
    x0 = 0.5 * c.stroke_m
    pc = _balance_pressure(pp, x0) + sign * 3.0 * c.static_friction_n / c.piston_area_m2
    y = rest_state(pp, x0, pc)
    v0 = gas_volume(p, x0)
    inv0 = pc * v0**g
    mass0 = pc * v0 / pp.air_temperature_k
    for _ in range(10):
        _step(y, p, 0.0, 0.0)
    v1 = gas_volume(p, y[L.X_CYL])
    assert sign * (y[L.X_CYL] - x0) > 1e-4
    assert y[L.P_CYL] * v1**g == pytest.approx(inv0, rel=1e-6)
    assert y[L.P_CYL] * v1 / y[L.T_GAS] == pytest.approx(mass0, rel=1e-6)  # mass conserved
    assert sign * (y[L.T_GAS] - pp.air_temperature_k) < 0.0  # expansion cools, compression heats
