"""The measured properties of thesis chapter 5 (and 6.6.1), each with a stated tolerance.

The nominal plant (``PlantParams()``) is the thesis's bench set-up: cold coils
(R_0 = 100 Ω at 300 K) and the free-wheel diode removed (fast-decay clamp), as in 5.7.
"""

import dataclasses

import numpy as np
import pytest

from pneumo_env import analysis as A
from pneumo_env.demo import PULSE_DUTY, full_stroke_pressure_pa
from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.plant import Plant, rest_state

NOMINAL = PlantParams()
P_ATM = NOMINAL.atmospheric_pressure_pa
P_X0 = NOMINAL.rest_pressure_pa  # ≈ 2 bar: cylinder pressure with the piston at x = 0
P_FULL = full_stroke_pressure_pa(NOMINAL)  # pressure that holds the piston at full stroke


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


@pytest.mark.parametrize("valve", ["supply", "exhaust"])
@pytest.mark.parametrize("pressure", [P_X0, P_FULL])
def test_valve_stops_reclosing_above_about_80_to_85_percent(valve, pressure):
    """5.1: above ~80-85 % the valve no longer closes between periods (tolerance: 78-90 %;
    v1 measures 83-89 %)."""
    limit = A.reclose_limit_duty(NOMINAL, valve, pressure)
    assert 0.78 <= limit <= 0.90, limit
    assert A.openings_per_period(NOMINAL, valve, limit + 0.02, pressure) == 0.0


@pytest.mark.parametrize(
    ("valve", "pressure", "thesis"),
    [
        ("supply", P_X0, 0.20),
        ("supply", P_FULL, 0.30),
        ("exhaust", P_X0, 0.30),
        ("exhaust", P_FULL, 0.20),
    ],
)
def test_opening_duty_matches_6_6_1(valve, pressure, thesis):
    """6.6.1: the supply valve opens at ~20 % near x = 0 and ~30 % near full stroke, the
    exhaust valve at ~30 % and ~20 %. Tolerance: within 1.5 duty points (plunger leaving its
    seat by 5 % of its stroke, the opening count's definition)."""
    duty = A.opening_duty(NOMINAL, valve, pressure)
    assert abs(duty - thesis) <= 0.015, duty


def test_opening_duty_by_lift_criterion_is_higher_and_follows_pressure():
    """Reaching 90 % of the plunger stroke takes more duty than leaving the seat (3-6 points
    here), with the same pressure dependence (supply up, exhaust down with P_cyl)."""
    for valve, sign in (("supply", 1.0), ("exhaust", -1.0)):
        seat = [A.opening_duty(NOMINAL, valve, p) for p in (P_X0, P_FULL)]
        lift = [A.opening_duty(NOMINAL, valve, p, lift_fraction=0.9) for p in (P_X0, P_FULL)]
        for s_, l_ in zip(seat, lift, strict=True):
            assert 0.02 <= l_ - s_ <= 0.07, (valve, seat, lift)
        assert sign * (lift[1] - lift[0]) >= 0.05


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
    after the first pulse, which only takes the pressure through the friction band).
    Pulses of ``PULSE_DUTY`` = 40 %, above both valves' thresholds (see its docstring)."""
    sup = np.diff(A.pulse_steps(NOMINAL, "supply", PULSE_DUTY, 8))
    assert np.all(sup > 0)
    assert np.all(np.diff(sup) < 0)  # strictly shrinking
    assert sup[-1] < 0.6 * sup[0]
    exh = -np.diff(A.pulse_steps(NOMINAL, "exhaust", PULSE_DUTY, 8, start_position_m=0.03))[1:]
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
    """5.7: with the diode the plunger stays open longer after the falling PWM edge than with
    the fast-decay clamp (at 50 % duty, 3 bar). The thesis gives no figure; tolerance: at
    least 20 % and 0.5 ms longer (v1 nominal: supply 5.3 vs 4.0 ms, exhaust 4.3 vs 3.3 ms)."""
    diode = with_valves(NOMINAL, off_phase="diode")
    clamp = with_valves(NOMINAL, off_phase="clamp")
    for valve in ("supply", "exhaust"):
        t_diode = A.open_time_after_edge(diode, valve, 0.5, 3e5)
        t_clamp = A.open_time_after_edge(clamp, valve, 0.5, 3e5)
        assert t_clamp > 0.0
        assert t_diode >= max(1.2 * t_clamp, t_clamp + 0.5e-3), (valve, t_diode, t_clamp)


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
