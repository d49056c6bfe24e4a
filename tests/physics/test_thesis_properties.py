"""The measured properties of thesis chapter 5 (and 6.6.1), each with a stated tolerance.

The nominal plant (``PlantParams()``) is the thesis's bench set-up: cold coils
(R_0 = 100 Ω at 300 K) and the free-wheel diode removed (fast-decay clamp), as in 5.7.
"""

import dataclasses

import numpy as np
import pytest

from pneumo_env import analysis as A
from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.plant import Plant, rest_state

NOMINAL = PlantParams()
P_ATM = NOMINAL.atmospheric_pressure_pa
P_X0 = NOMINAL.rest_pressure_pa  # ≈ 2 bar: cylinder pressure with the piston at x = 0
P_FULL = (
    P_ATM
    + (
        NOMINAL.cylinder.spring_rate_n_per_m * NOMINAL.cylinder.stroke_m
        + NOMINAL.cylinder.spring_preload_n
    )
    / NOMINAL.cylinder.piston_area_m2
)  # pressure that holds the piston at full stroke


def with_valves(params: PlantParams, **changes) -> PlantParams:
    return params.replace(
        supply=dataclasses.replace(params.supply, **changes),
        exhaust=dataclasses.replace(params.exhaust, **changes),
    )


@pytest.mark.parametrize(("valve", "pressure"), [("supply", P_X0), ("exhaust", P_FULL)])
def test_no_opening_below_about_15_to_20_percent(valve, pressure):
    """5.1: at 50 Hz a valve does not open below ~15-20 % duty (tolerance: 14-22 %)."""
    duty = A.opening_duty(NOMINAL, valve, pressure)
    assert 0.14 <= duty <= 0.22, duty
    assert A.openings_per_period(NOMINAL, valve, duty - 0.01, pressure) == 0.0
    assert A.openings_per_period(NOMINAL, valve, duty + 0.01, pressure) == 1.0


@pytest.mark.parametrize(("valve", "pressure"), [("supply", P_X0), ("exhaust", P_FULL)])
def test_valve_stops_reclosing_above_about_80_to_85_percent(valve, pressure):
    """5.1: above ~80-85 % the valve no longer closes between periods (tolerance: 78-88 %)."""
    limit = A.reclose_limit_duty(NOMINAL, valve, pressure)
    assert 0.78 <= limit <= 0.88, limit
    assert A.openings_per_period(NOMINAL, valve, limit + 0.02, pressure) == 0.0


def test_opening_duty_follows_cylinder_pressure():
    """6.6.1: supply opening duty rises with cylinder pressure, exhaust opening duty falls.

    Thesis: supply ~20 % near x = 0 and ~30 % near full stroke; exhaust ~30 % near x = 0
    and ~20 % near full stroke. Tolerance: each within 14-32 %, and the change from x = 0
    to full stroke at least 4 duty points in the stated direction.
    """
    sup_low = A.opening_duty(NOMINAL, "supply", P_X0)
    sup_high = A.opening_duty(NOMINAL, "supply", P_FULL)
    exh_low = A.opening_duty(NOMINAL, "exhaust", P_X0)
    exh_high = A.opening_duty(NOMINAL, "exhaust", P_FULL)
    for d in (sup_low, sup_high, exh_low, exh_high):
        assert 0.14 <= d <= 0.32
    assert sup_high - sup_low >= 0.04
    assert exh_low - exh_high >= 0.04


def test_piston_leaves_x0_at_about_2_bar():
    """5.5: the cylinder pressure is ~2 bar absolute when the piston leaves x = 0 (±0.3 bar)."""
    p_leave = A.pressure_when_piston_leaves_x0(NOMINAL)
    assert abs(p_leave - 2.0e5) <= 0.3e5, p_leave


def test_system_integrates_and_exhaust_needs_about_five_openings():
    """5.4, Figure 5.6: 50 % supply drives the piston to its stop; 50 % exhaust then takes
    about five openings (3 to 7) before the piston moves."""
    r = A.fill_then_vent(NOMINAL, duty=0.5, fill_periods=25, vent_periods=40)
    x = r["position_m"]
    stroke = NOMINAL.cylinder.stroke_m
    assert x[25] == pytest.approx(stroke, abs=1e-9)  # at the end stop
    assert np.all(np.diff(x[:26]) >= -1e-12)  # monotone while filling: integrating
    assert 3 <= r["openings_before_motion"] <= 7, r["openings_before_motion"]
    assert x[-1] < 0.1 * stroke  # and the exhaust keeps integrating down


def test_supply_steps_shrink_exhaust_steps_equal():
    """5.5, Figure 5.7: equal supply pulses give shrinking steps as the piston extends;
    equal exhaust pulses give near-equal steps (tolerance: within ±15 % of their mean,
    after the first pulse, which only takes the pressure through the friction band)."""
    sup = np.diff(A.pulse_steps(NOMINAL, "supply", 0.3, 8))
    assert np.all(sup > 0)
    assert np.all(np.diff(sup) < 0)  # strictly shrinking
    assert sup[-1] < 0.6 * sup[0]
    exh = -np.diff(A.pulse_steps(NOMINAL, "exhaust", 0.3, 8, start_position_m=0.03))[1:]
    assert np.all(exh > 0)
    assert np.max(np.abs(exh / exh.mean() - 1.0)) <= 0.15, exh


@pytest.mark.parametrize(("valve", "start"), [("supply", 0.0), ("exhaust", 0.03)])
def test_hot_coil_needs_more_duty(valve, start):
    """5.2, Figure 5.3: ~30 % PWM at one temperature acts like ~40 % at a higher one.

    Cold 20 °C vs hot 120 °C (the ends of Figure 5.3): the hot duty that moves the
    piston as far in three pulses as 30 % does cold lies in 36-45 %.
    """
    cold = with_valves(NOMINAL, coil_temperature_k=293.15)
    hot = with_valves(NOMINAL, coil_temperature_k=393.15)
    target = abs(np.ptp(A.pulse_steps(cold, valve, 0.30, 3, start_position_m=start)))
    moved = [
        abs(np.ptp(A.pulse_steps(hot, valve, d, 3, start_position_m=start)))
        for d in np.arange(0.30, 0.50, 0.01)
    ]
    equivalent = 0.30 + 0.01 * int(np.argmax(np.array(moved) >= target))
    assert moved[-1] >= target
    assert 0.36 <= equivalent <= 0.45, equivalent


def test_freewheel_diode_keeps_valve_open_longer():
    """5.7: with the diode the plunger stays open longer after the falling PWM edge (≥ 1 ms
    longer at 50 % duty, 3 bar) than with the fast-decay clamp."""
    diode = with_valves(NOMINAL, off_phase="diode")
    clamp = with_valves(NOMINAL, off_phase="clamp")
    for valve in ("supply", "exhaust"):
        t_diode = A.open_time_after_edge(diode, valve, 0.5, 3e5)
        t_clamp = A.open_time_after_edge(clamp, valve, 0.5, 3e5)
        assert t_clamp > 0.0
        assert t_diode >= t_clamp + 1.0e-3, (valve, t_diode, t_clamp)


def test_pressure_change_inside_friction_band_does_not_move_piston():
    """(2.24): a held piston stays exactly still while |F_e| < F_s, whatever the pressure does."""
    x0 = 0.015
    y = rest_state(NOMINAL, x0)
    band = 0.9 * NOMINAL.cylinder.static_friction_n / NOMINAL.cylinder.piston_area_m2
    for dp in (+band, -band):
        plant = Plant(NOMINAL)
        s = y.copy()
        s[L.P_CYL] += dp
        plant.reset(s)
        for _ in range(10):
            plant.step(0.0, 0.0)
        assert plant.piston_position_m == x0
        assert plant.state[L.V_CYL] == 0.0
    # ... and just outside the band it moves.
    plant = Plant(NOMINAL)
    s = y.copy()
    s[L.P_CYL] += 1.2 * band / 0.9
    plant.reset(s)
    plant.step(0.0, 0.0)
    assert plant.piston_position_m > x0
