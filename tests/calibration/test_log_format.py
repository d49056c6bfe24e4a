"""The log format: round trip, resampling, and one clear error per kind of bad log."""

from __future__ import annotations

import numpy as np
import pytest

from pneumo_env.calibration.logs import LogError, load_log, resample

PERIOD, STROKE = 0.02, 0.03


def _write(path, header, rows):
    path.write_text(",".join(header) + "\n" + "\n".join(",".join(map(str, r)) for r in rows) + "\n")
    return path


def _good_rows(n=5):
    return [[k * PERIOD, 0.5, 0.0, 0.001 * k] for k in range(n)]


HEADER = ["time_s", "duty_supply", "duty_exhaust", "position_m"]


def test_round_trip_generated_log(log_dir):
    log = load_log(log_dir / "calibration.csv", PERIOD, STROKE)
    assert len(log) == 1200
    assert log.duties.shape == (1200, 2) and log.pressure_pa is not None
    assert np.all(np.diff(log.time_s) > 0)


def test_percent_and_voltage_columns(tmp_path):
    rows = [[k * PERIOD, 50.0, 0.0, 0.001] for k in range(3)]
    p = _write(
        tmp_path / "pct.csv", ["time_s", "duty_supply_pct", "duty_exhaust_pct", "position_m"], rows
    )
    assert np.allclose(load_log(p, PERIOD, STROKE).duties[:, 0], 0.5)
    rows = [[k * PERIOD, 14.0, 28.0, 0.001] for k in range(3)]
    p = _write(
        tmp_path / "v.csv",
        ["time_s", "pwm_voltage_supply_v", "pwm_voltage_exhaust_v", "position_m"],
        rows,
    )
    assert np.allclose(load_log(p, PERIOD, STROKE, pwm_voltage_v=28.0).duties, [0.5, 1.0])


def test_resample_fast_log():
    t = np.arange(100) * 0.001
    duty = np.column_stack([(np.arange(100) // 20) / 10, np.zeros(100)])
    log = resample(t, duty, t * 0.1, PERIOD)
    assert len(log) == 5
    assert np.allclose(np.diff(log.time_s), PERIOD)
    assert np.allclose(log.duties[:, 0], np.arange(5) / 10)
    assert np.allclose(log.position_m, log.time_s * 0.1)


def test_missing_column(tmp_path):
    p = _write(
        tmp_path / "a.csv", ["time_s", "duty_supply", "duty_exhaust"], [r[:3] for r in _good_rows()]
    )
    with pytest.raises(LogError, match="missing required column 'position_m'"):
        load_log(p, PERIOD, STROKE)


def test_missing_duty_column(tmp_path):
    p = _write(
        tmp_path / "a.csv",
        ["time_s", "duty_supply", "position_m"],
        [[r[0], r[1], r[3]] for r in _good_rows()],
    )
    with pytest.raises(LogError, match="missing duty columns"):
        load_log(p, PERIOD, STROKE)


def test_time_not_increasing(tmp_path):
    rows = _good_rows()
    rows[3][0] = rows[2][0]
    with pytest.raises(LogError, match=r"'time_s' is not strictly increasing at row 3"):
        load_log(_write(tmp_path / "a.csv", HEADER, rows), PERIOD, STROKE)


def test_time_not_at_pwm_period(tmp_path):
    rows = [[k * 0.001, 0.5, 0.0, 0.001] for k in range(5)]
    with pytest.raises(LogError, match=r"'time_s', row 1 .* not the PWM period"):
        load_log(_write(tmp_path / "a.csv", HEADER, rows), PERIOD, STROKE)


def test_nan(tmp_path):
    rows = _good_rows()
    rows[2][3] = "nan"
    with pytest.raises(LogError, match=r"'position_m', row 2 .* NaN"):
        load_log(_write(tmp_path / "a.csv", HEADER, rows), PERIOD, STROKE)


def test_not_a_number(tmp_path):
    rows = _good_rows()
    rows[1][1] = "high"
    with pytest.raises(LogError, match=r"'duty_supply', line 3: 'high' is not a number"):
        load_log(_write(tmp_path / "a.csv", HEADER, rows), PERIOD, STROKE)


@pytest.mark.parametrize(
    ("col", "value", "name"),
    [
        (1, 1.2, "duty_supply"),
        (2, -0.1, "duty_exhaust"),
        (3, 0.05, "position_m"),
        (3, -0.01, "position_m"),
    ],
)
def test_out_of_range(tmp_path, col, value, name):
    rows = _good_rows()
    rows[4][col] = value
    with pytest.raises(LogError, match=rf"'{name}', row 4 .* outside the physical range"):
        load_log(_write(tmp_path / "a.csv", HEADER, rows), PERIOD, STROKE)


def test_negative_pressure(tmp_path):
    rows = [[*r, 2e5] for r in _good_rows()]
    rows[0][4] = -1.0
    with pytest.raises(LogError, match=r"'pressure_pa', row 0 .* outside the physical range"):
        load_log(_write(tmp_path / "a.csv", [*HEADER, "pressure_pa"], rows), PERIOD, STROKE)
