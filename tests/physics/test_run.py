"""physics/run.py: the one way into the kernels for a single plant.

The runner must reproduce the bare kernel bit for bit, turn every failure status into
one PlantError that names the status, the period, the time and the duties, and take
the PWM period from the parameters.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from pneumo_env import plant as plant_module
from pneumo_env.calibration.simulation import simulate_log
from pneumo_env.params import PlantParams, SolverParams
from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import STATUS_NONFINITE, STATUS_TOO_MANY_STEPS, step_period
from pneumo_env.physics.run import PlantError, PlantRunner, plant_error, status_text
from pneumo_env.plant import Plant, rest_state, simulate

PARAMS = PlantParams()
DUTIES = np.random.default_rng(7).uniform(0.0, 1.0, (40, 2)) * (
    np.random.default_rng(8).random((40, 1)) < 0.7
)


def _kernel_run(params: PlantParams, duties: np.ndarray, y: np.ndarray):
    p = params.to_array()
    trace, ntrace = np.empty((0, L.N_TRACE_COLS)), np.zeros(1, np.int64)
    states, openings, total = [], [], 0
    for ds, de in duties:
        c = np.zeros(2, np.int64)
        n = step_period(y, p, ds, de, c, trace, ntrace)
        assert n >= 0
        total += n
        states.append(y.copy())
        openings.append(c)
    return np.array(states), np.array(openings), total


def test_plant_error_is_re_exported_by_plant() -> None:
    assert plant_module.PlantError is PlantError
    assert issubclass(PlantError, RuntimeError)


def test_runner_step_and_run_equal_the_bare_kernel_bit_for_bit() -> None:
    y0 = rest_state(PARAMS, 0.01)
    expect_states, expect_openings, expect_total = _kernel_run(PARAMS, DUTIES, y0.copy())
    assert expect_openings.sum() > 10  # the sequence opens valves
    run = PlantRunner(PARAMS.to_array())
    y = y0.copy()
    total = 0
    for k, (ds, de) in enumerate(DUTIES):
        total += run.step(y, ds, de)
        assert np.array_equal(y, expect_states[k])
        assert np.array_equal(run.openings, expect_openings[k])
    assert total == expect_total
    y = y0.copy()
    states, openings, total = run.run(y, DUTIES)
    assert np.array_equal(states, expect_states)
    assert np.array_equal(openings, expect_openings)
    assert total == expect_total
    assert np.array_equal(y, expect_states[-1])


def test_plant_and_simulate_equal_the_bare_kernel() -> None:
    y0 = rest_state(PARAMS, 0.01)
    expect_states, expect_openings, _ = _kernel_run(PARAMS, DUTIES, y0.copy())
    plant = Plant(PARAMS)
    plant.reset(y0)
    for k, (ds, de) in enumerate(DUTIES):
        r = plant.step(ds, de)
        assert np.array_equal(plant.state, expect_states[k])
        assert np.array_equal(r.openings, expect_openings[k])
    for trace in (False, True):
        out = simulate(PARAMS, DUTIES, state=y0, trace=trace)
        assert np.array_equal(out["states"][0], y0)
        assert np.array_equal(out["states"][1:], expect_states)
        assert np.array_equal(out["openings"], expect_openings)
    tr = out["trace"]
    # one clock over the whole run (period ends and starts agree to rounding)
    assert np.all(np.diff(tr[:, L.TRACE_TIME]) >= -1e-15)
    assert tr[-1, L.TRACE_TIME] == pytest.approx(len(DUTIES) * PARAMS.period_s, rel=1e-12)


def test_trace_rows_match_the_state_after_the_period() -> None:
    run = PlantRunner(PARAMS.to_array())
    y = rest_state(PARAMS)
    run.step(y, 0.6, 0.0, trace_rows=5000)
    tr = run.trace()
    assert tr.shape[1] == L.N_TRACE_COLS and len(tr) > 10
    assert tr[0, L.TRACE_TIME] == 0.0
    assert tr[-1, L.TRACE_TIME] == pytest.approx(PARAMS.period_s, abs=1e-12)
    assert np.array_equal(tr[-1, L.TRACE_STATE : L.TRACE_STATE + L.N_STATE], y)
    assert tr[0, L.TRACE_VOLTAGE[L.SUPPLY]] == PARAMS.pwm_voltage_v
    run.step(y, 0.0, 0.0)
    assert len(run.trace()) == 0  # an untraced step records nothing


@pytest.mark.parametrize("frequency_hz", [25.0, 50.0, 100.0])
def test_the_pwm_period_comes_from_the_parameters(frequency_hz: float) -> None:
    params = PARAMS.replace(pwm_frequency_hz=frequency_hz)
    plant = Plant(params)
    assert PlantRunner(params.to_array()).period_s == 1.0 / frequency_hz
    for _ in range(3):
        plant.step(0.5, 0.0)
    assert plant.time_s == pytest.approx(3.0 / frequency_hz, rel=1e-12)
    out = simulate(params, np.full((4, 2), 0.2), trace=True)
    assert np.allclose(np.diff(out["t"]), 1.0 / frequency_hz, rtol=1e-12)
    assert out["trace"][-1, L.TRACE_TIME] == pytest.approx(4.0 / frequency_hz, rel=1e-12)


def test_non_finite_state_raises_one_plant_error_naming_status_time_and_duties() -> None:
    plant = Plant(PARAMS)
    plant.step(0.3, 0.0)
    plant.step(0.3, 0.0)
    plant.state[L.P_CYL] = np.nan
    with pytest.raises(PlantError) as info:
        plant.step(0.25, 0.5)
    err = info.value
    assert err.status == STATUS_NONFINITE
    assert err.period == 2 and err.time_s == pytest.approx(2 * PARAMS.period_s)
    assert err.duties == (0.25, 0.5)
    msg = str(err)
    for part in ("status 1", "non-finite state", "period 2", "t = 0.040000 s", "0.25", "0.5"):
        assert part in msg, (part, msg)


def test_sequence_failure_names_the_failed_period() -> None:
    run = PlantRunner(PARAMS.to_array())
    y = rest_state(PARAMS)
    y[L.I_SUP] = np.inf
    with pytest.raises(PlantError, match="period 0 starting at t = 1.000000 s") as info:
        run.run(y, np.full((3, 2), 0.4), time_s=1.0)
    assert info.value.status == STATUS_NONFINITE and info.value.duties == (0.4, 0.4)


def test_calibration_log_failure_is_a_plant_error() -> None:
    y0 = rest_state(PARAMS)
    y0[L.X_CYL] = np.nan
    with pytest.raises(PlantError, match="non-finite"):
        simulate_log(PARAMS, np.full((5, 2), 0.3), y0)


def test_runaway_substeps_raise_status_2() -> None:
    """A piston sliding a whole period at 10 ns substeps exceeds MAX_SUBSTEPS in a segment."""
    tiny = SolverParams(fine_step_s=1e-8, piston_step_s=1e-8, coarse_step_s=1e-8)
    params = PARAMS.replace(solver=tiny)
    c = params.cylinder
    x0 = 0.5 * c.stroke_m
    p_bal = params.atmospheric_pressure_pa + (c.spring_rate_n_per_m * x0 + c.spring_preload_n) / (
        c.piston_area_m2
    )
    plant = Plant(params)
    plant.reset(rest_state(params, x0, p_bal + 3.0 * c.static_friction_n / c.piston_area_m2))
    with pytest.raises(PlantError, match="status 2") as info:
        plant.step(0.0, 0.0)
    assert info.value.status == STATUS_TOO_MANY_STEPS


def test_status_texts_and_error_factory() -> None:
    assert status_text(STATUS_NONFINITE) == "non-finite state"
    assert "substeps" in status_text(STATUS_TOO_MANY_STEPS)
    assert status_text(99) == "unknown status"
    err = plant_error(-STATUS_TOO_MANY_STEPS, 0.5, 25, 0.1, 0.2)
    assert err.status == 2 and err.period == 25 and "state" not in str(err)


def test_runner_rejects_a_wrong_parameter_vector_and_duty_shape() -> None:
    with pytest.raises(ValueError, match="shape"):
        PlantRunner(np.zeros(3))
    with pytest.raises(ValueError, match="shape"):
        PlantRunner(PARAMS.to_array()).run(rest_state(PARAMS), np.zeros((4, 3)))
    with pytest.raises(ValueError, match=r"duties\[1, 0\]"):
        simulate(PARAMS, np.array([[0.1, 0.0], [1.5, 0.0]]))


def test_runner_copies_nothing_it_should_not() -> None:
    """The runner works on the caller's state in place, like the kernel."""
    run = PlantRunner(dataclasses.replace(PARAMS).to_array())
    y = rest_state(PARAMS)
    before = y.copy()
    run.step(y, 0.9, 0.0)
    assert not np.array_equal(y, before)
