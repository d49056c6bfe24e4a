"""The coil models: the thesis's (2.7)-(2.8) and the energy-consistent option.

``coil_model="energy_consistent"`` takes one inductance law, L(x) = L_leak +
μ0·N²·A_p/(x_0 − x), for the circuit (the full (2.6), back-EMF included) and the force
(½·i²·dL/dx, which is (2.13)). These tests check the law, the force, the energy
balance over whole PWM periods with plunger flight, the exact quiet path and the
closed-form lift-off for the new model, and that the thesis model is left as it was.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from pneumo_env.analysis import fixed_pressure_plant
from pneumo_env.params import MU_0, PlantParams, plant_params
from pneumo_env.physics import layout as L
from pneumo_env.physics.energy import audit_period, magnetic_energy, plunger_energy
from pneumo_env.physics.valve import coil_current_rate, inductance, magnetic_force
from pneumo_env.plant import Plant, rest_state

NOMINAL = plant_params("v0")  # recorded (golden) / sized on the v0 nominal at 93bdc52


def with_coil(params: PlantParams, **changes) -> PlantParams:
    return params.replace(
        supply=dataclasses.replace(params.supply, **changes),
        exhaust=dataclasses.replace(params.exhaust, **changes),
    )


EC = with_coil(NOMINAL, coil_model="energy_consistent")
EC_LEAK = with_coil(NOMINAL, coil_model="energy_consistent", leakage_inductance_h=0.1)


def fixed_pressure(params: PlantParams, pressure_pa: float) -> tuple[PlantParams, np.ndarray]:
    """Params and rest state with a cylinder pressure that cannot change (huge volume, held)."""
    plant = fixed_pressure_plant(params, pressure_pa)
    return plant.params, plant.state.copy()


# ----------------------------------------------------------------------- the law itself
def test_default_is_the_thesis_coil() -> None:
    assert NOMINAL.supply.coil_model == NOMINAL.exhaust.coil_model == "thesis"
    p = NOMINAL.to_array()
    for base in L.VALVE_BLOCK:
        assert p[base + L.VP_COIL_MODEL] == 0.0
        assert p[base + L.VP_L_SEATED] == NOMINAL.supply.inductance_h


@pytest.mark.parametrize("params", [EC, EC_LEAK], ids=["no_leak", "leak_0.1H"])
def test_energy_consistent_inductance_is_the_gap_law(params: PlantParams) -> None:
    v = params.supply
    p = params.to_array()
    for x in (0.0, 0.5 * v.stroke_m, v.stroke_m):
        expect = v.leakage_inductance_h + MU_0 * v.turns**2 * v.pole_area_m2 / (v.air_gap_m - x)
        assert inductance(p, 0, x) == pytest.approx(expect, rel=1e-12)
        assert v.inductance_at_h(x) == pytest.approx(expect, rel=1e-12)
    assert p[L.VP_L_SEATED] == pytest.approx(inductance(p, 0, 0.0), rel=1e-15)


def test_nominal_gap_inductance_is_073_to_091_henry() -> None:
    """The issue's figures: today's N, A_p, x_0 give 0.73 H seated, 0.91 H at full lift."""
    v = EC.supply
    assert v.inductance_at_h(0.0) == pytest.approx(0.7345, abs=5e-4)
    assert v.inductance_at_h(v.stroke_m) == pytest.approx(0.9094, abs=5e-4)


@pytest.mark.parametrize("frac", [0.0, 0.3, 0.9])
@pytest.mark.parametrize("i", [0.05, 0.28])
def test_force_is_half_i_squared_dl_dx(frac: float, i: float) -> None:
    """(2.13) is the co-energy force ½·i²·dL/dx of the energy-consistent L(x)."""
    p = EC.to_array()
    x = frac * EC.supply.stroke_m
    dx = 1e-9
    dl_dx = (inductance(p, 0, x + dx) - inductance(p, 0, x - dx)) / (2 * dx)
    assert magnetic_force(p, 0, i, x) == pytest.approx(0.5 * i * i * dl_dx, rel=1e-6)


def test_energy_consistent_rate_includes_the_back_emf() -> None:
    """di/dt = (u − R·i − i·(dL/dx)·ẋ)/L(x), the full (2.6)."""
    v = EC.supply
    p = EC.to_array()
    i, x, vel, u = 0.15, 0.2 * v.stroke_m, 0.5, 28.0
    two_k = MU_0 * v.turns**2 * v.pole_area_m2
    gap = v.air_gap_m - x
    expect = (u - v.coil_resistance_at_temperature_ohm * i - i * two_k / gap**2 * vel) / (
        two_k / gap
    )
    assert coil_current_rate(p, 0, u, i, x, vel, False) == pytest.approx(expect, rel=1e-9)
    # A rising plunger brakes the current: the back-EMF is i·dL/dx·ẋ ≈ 12 V here.
    assert coil_current_rate(p, 0, u, i, x, vel, False) < coil_current_rate(
        p, 0, u, i, x, 0.0, False
    )
    assert coil_current_rate(p, 0, -10.0, 0.0, x, vel, True) == 0.0


# ------------------------------------------------------------------- energy balance
PERIODS = [(0.6, 0.0), (0.6, 0.5), (0.0, 0.6), (0.45, 0.0)]
AUDIT_STEP = 1e-6  # s
TOL_J = 1e-9  # J; ∫u·i per period is 27-54 mJ, so this is ~3e-8 of the electrical work


def _audit(params: PlantParams):
    """Per period and valve: (∫u·i, circuit residual, mechanical residual, impact loss)."""
    p = params.to_array()
    y = rest_state(params, 0.01)
    counts = np.zeros(2, dtype=np.int64)
    rows = []
    for ds, de in PERIODS:
        acc = np.zeros((L.N_VALVES, L.N_ENERGY))
        y0 = y.copy()
        audit_period(y, p, ds, de, AUDIT_STEP, acc, counts)
        for k in range(L.N_VALVES):
            a = acc[k]
            d_mag = magnetic_energy(p, k, y) - magnetic_energy(p, k, y0)
            d_mech = plunger_energy(p, k, y) - plunger_energy(p, k, y0)
            circuit = a[L.EN_ELECTRIC] - d_mag - a[L.EN_MAGNET] - a[L.EN_RESISTIVE] - a[L.EN_CLAMP]
            mech = a[L.EN_MAGNET] + a[L.EN_PRESSURE] - d_mech - a[L.EN_DAMPING] - a[L.EN_IMPACT]
            rows.append((ds if k == 0 else de, a[L.EN_ELECTRIC], circuit, mech, a[L.EN_IMPACT]))
    return rows, counts


def test_energy_consistent_coil_balances_energy_over_periods_with_flight() -> None:
    """∫u·i = Δ(½Li²) + ∫F_M·ẋ + ∫R·i², and ∫F_M·ẋ is the plunger's energy bookkeeping."""
    rows, counts = _audit(EC)
    assert counts.tolist() == [3, 2]  # every driven period opened its valve
    for duty, work, circuit, mech, impact in rows:
        if duty > 0.0:
            assert work > 0.02 and impact > 1e-4  # the coil was driven and the plunger flew
        assert abs(circuit) <= TOL_J, (duty, circuit)
        assert abs(mech) <= TOL_J, (duty, mech)


def test_thesis_coil_does_not_balance_energy() -> None:
    """The same audit on (2.7)-(2.8): the plunger's mechanics balance, the circuit does not.

    The circuit misses the magnet's work (and ½·i²·α_L·ẋ): more than 2 mJ per period
    with flight, against a tolerance of 1 nJ above.
    """
    rows, counts = _audit(NOMINAL)
    assert counts.tolist() == [3, 2]
    for duty, _, circuit, mech, _ in rows:
        assert abs(mech) <= TOL_J
        if duty > 0.0:
            assert circuit < -2e-3, (duty, circuit)


# --------------------------------------------- quiet path and closed-form lift-off
@pytest.mark.parametrize("params", [NOMINAL, EC, EC_LEAK], ids=["thesis", "ec", "ec_leak"])
@pytest.mark.parametrize("valve", [0, 1])
def test_lift_off_instant_and_current_follow_the_closed_form(params: PlantParams, valve: int):
    """From rest at duty 1 the seated coil is a plain RL circuit with L = L(0) of the model."""
    pp, y0 = fixed_pressure(params, 3.0e5)
    v = (pp.supply, pp.exhaust)[valve]
    dp = pp.supply_pressure_pa - 3.0e5 if valve == 0 else 3.0e5 - pp.atmospheric_pressure_pa
    need = v.spring_preload_n - v.orifice_area_m2 * dp
    i_lift = v.air_gap_m * math.sqrt(need / v.magnetic_constant)  # (2.13) = (2.15) seated
    r = v.coil_resistance_at_temperature_ohm
    i_inf = pp.pwm_voltage_v / r
    tau = v.inductance_at_h(0.0) / r
    t_lift = tau * math.log(i_inf / (i_inf - i_lift))
    plant = Plant(pp)
    plant.reset(y0)
    duties = (1.0, 0.0) if valve == 0 else (0.0, 1.0)
    tr = plant.step(*duties, trace=True).trace
    lift = tr[:, L.TRACE_STATE + L.VALVE_LIFT[valve]]
    first = int(np.argmax(lift > 0.0))
    assert first > 0
    t_seated_last = tr[first - 1, L.TRACE_TIME]
    assert t_seated_last == pytest.approx(t_lift, abs=1e-7)
    i_at = tr[first - 1, L.TRACE_STATE + L.VALVE_CURRENT[valve]]
    assert i_at == pytest.approx(i_lift, rel=1e-6)


@pytest.mark.parametrize("duty", [0.1, 0.5])
def test_seated_energy_consistent_coil_charges_with_its_seated_inductance(duty: float) -> None:
    """A plunger the magnet cannot lift: one period is the exact RL solution with L(0).

    0 V off-phase, so that the current is still non-zero at the period end.
    """
    pp = with_coil(NOMINAL, coil_model="energy_consistent", spring_preload_n=1e4, off_phase="zero")
    v = pp.supply
    plant = Plant(pp)
    tr = plant.step(duty, 0.0, trace=True).trace
    r = v.coil_resistance_at_temperature_ohm
    tau = v.inductance_at_h(0.0) / r
    t_on = duty * pp.period_s
    i_on = pp.pwm_voltage_v / r * (1.0 - math.exp(-t_on / tau))
    i_end = i_on * math.exp(-(pp.period_s - t_on) / tau)
    at_edge = tr[np.argmin(abs(tr[:, L.TRACE_TIME] - t_on)), L.TRACE_STATE + L.I_SUP]
    assert at_edge == pytest.approx(i_on, rel=1e-9)
    assert plant.state[L.I_SUP] == pytest.approx(i_end, rel=1e-9)
    assert plant.state[L.X_SUP] == 0.0


# ----------------------------------------------------------------- what the EMF does
def _flight_current(params: PlantParams) -> tuple[np.ndarray, np.ndarray]:
    """Supply coil current and lift during a period at duty 0.5 (after one settling period)."""
    pp, y0 = fixed_pressure(params, params.rest_pressure_pa)
    plant = Plant(pp)
    plant.reset(y0)
    plant.step(0.5, 0.0)
    tr = plant.step(0.5, 0.0, trace=True).trace
    on = tr[:, L.TRACE_TIME] <= 0.5 * pp.period_s
    return tr[on, L.TRACE_STATE + L.I_SUP], tr[on, L.TRACE_STATE + L.V_SUP]


def test_energy_consistent_current_dips_while_the_plunger_rises() -> None:
    """The back-EMF makes the on-phase current fall during the stroke (the motion signature)."""
    i, vel = _flight_current(EC)
    rising = vel > 0.0
    assert rising.sum() > 5
    di = np.diff(i)
    assert (di[rising[1:]] < 0.0).any()
    peak = i[rising].max()
    assert peak - i[rising][-1] > 0.02 * peak  # a dip of more than 2 % of the current


def test_thesis_current_rises_monotonically_in_the_on_phase() -> None:
    i, vel = _flight_current(NOMINAL)
    assert (vel > 0.0).sum() > 5
    assert np.all(np.diff(i) >= 0.0)


def test_coil_model_is_validated_and_round_trips() -> None:
    with pytest.raises(ValueError, match="coil_model='linear'"):
        dataclasses.replace(NOMINAL.supply, coil_model="linear")
    with pytest.raises(ValueError, match="leakage_inductance_h"):
        dataclasses.replace(NOMINAL.supply, leakage_inductance_h=-0.1)
    assert PlantParams.from_dict(EC_LEAK.to_dict()) == EC_LEAK
