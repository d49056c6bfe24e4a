"""(4.1), (4.2), RMS, step-response and all-trajectory metrics on hand-made arrays."""

from __future__ import annotations

import numpy as np
import pytest

from pneumo_env.evaluation.metrics import (
    END_STOP_MARGIN,
    END_STOP_TOLERANCE,
    THESIS_WINDOWS_S,
    band_masks,
    duty_reversals,
    max_relative_error,
    mean_relative_error,
    metrics_of,
    rms_error,
    step_response,
    trajectory_metrics,
    window_slice,
)
from pneumo_env.evaluation.runner import Trajectory


def test_relative_errors_by_hand() -> None:
    r = np.array([0.0, 0.5, 0.5, 0.25])
    y = np.array([0.1, 0.4, 0.5, 0.25])
    # |e| = 0.1, 0.1, 0, 0; max|r| = 0.5
    assert mean_relative_error(r, y) == pytest.approx(0.2 / 4 / 0.5)
    assert max_relative_error(r, y) == pytest.approx(0.1 / 0.5)
    assert rms_error(r, y) == pytest.approx(np.sqrt(0.02 / 4))
    assert mean_relative_error(r, y, normaliser=1.0) == pytest.approx(0.05)


def test_perfect_tracking_is_zero() -> None:
    r = np.linspace(0, 1, 7)
    assert mean_relative_error(r, r) == 0.0 == max_relative_error(r, r) == rms_error(r, r)


def test_bad_inputs_raise() -> None:
    with pytest.raises(ValueError):
        mean_relative_error(np.zeros(3), np.zeros(3))  # max |reference| = 0
    with pytest.raises(ValueError):
        mean_relative_error(np.ones(3), np.ones(4))


def test_window_slice() -> None:
    t = np.arange(10) * 0.5
    assert window_slice(t, 1.0, 2.5) == slice(2, 5)


def test_step_response_by_hand() -> None:
    t = np.arange(8) * 0.1
    y = np.array([0.0, 0.3, 0.55, 0.52, 0.5, 0.5, 0.5, 0.5])
    m = step_response(t, y, 0.0, 0.5, band=0.01, tail_s=0.25)
    assert m["settling_time_s"] == pytest.approx(0.4)
    assert m["overshoot"] == pytest.approx(0.1)
    assert m["steady_state_error"] == pytest.approx(0.0)
    down = step_response(t, 1.0 - y, 1.0, 0.5, band=0.01)
    assert down["overshoot"] == pytest.approx(0.1)
    never = step_response(t, np.zeros(8), 0.0, 0.5)
    assert never["settling_time_s"] == np.inf and never["steady_state_error"] == 0.5


# ----------------------------------------------------------------- trajectory_metrics
DT = 0.02


def run(reference, position, duty=None, openings=None, **kw):
    r = np.asarray(reference, dtype=float)
    n = r.size
    t = DT * np.arange(1, n + 1)
    duty = np.zeros(n) if duty is None else duty
    openings = np.zeros((n, 2), dtype=int) if openings is None else openings
    return trajectory_metrics(t, r, position, duty, openings, **kw)


def test_a_constant_offset_gives_its_rms_in_percent_of_stroke() -> None:
    r = np.linspace(0.2, 0.8, 1000)
    m = run(r, r - 0.05)
    assert m["rms_error_pct"] == pytest.approx(5.0, abs=1e-9)
    assert m["mean_abs_error_pct"] == pytest.approx(5.0, abs=1e-9)
    assert m["max_abs_error_pct"] == pytest.approx(5.0, abs=1e-9)
    # (4.1)/(4.2) divide by the largest reference, 0.8: 1.25 × the stroke-normalised error
    assert m["reference_max"] == pytest.approx(0.8)
    assert m["mean_rel_error_pct"] == pytest.approx(1.25 * 5.0, abs=1e-9)
    assert m["max_rel_error_pct"] == pytest.approx(1.25 * 5.0, abs=1e-9)
    assert m["samples"] == 1000 and m["duration_s"] == pytest.approx(20.0)


def test_reference_bands_time_fractions_and_errors() -> None:
    # 10 samples: 4 at zero, 1 at 0.05, 2 at 0.3, 3 at 0.95; nothing in 0.5-0.9
    r = np.array([0, 0, 0, 0, 0.05, 0.3, 0.3, 0.95, 0.95, 0.95])
    e = np.array([0.01, 0.03, 0, 0, 0.02, 0.1, 0.0, 0.01, 0.01, 0.04])
    m = run(r, r + e)
    expected = {
        "zero": (0.4, 1.0), "below_0.1": (0.1, 2.0), "0.1-0.5": (0.2, 5.0),
        "above_0.9": (0.3, 2.0),
    }  # fmt: skip
    for band, (fraction, mae) in expected.items():
        assert m[f"band_{band}_time_fraction"] == pytest.approx(fraction)
        assert m[f"band_{band}_mean_abs_error_pct"] == pytest.approx(mae)
    assert m["band_0.5-0.9_time_fraction"] == 0.0
    assert np.isnan(m["band_0.5-0.9_mean_abs_error_pct"])  # empty band: NaN, no warning


def test_band_edges() -> None:
    masks = band_masks(np.array([0.0, 1e-3, 0.0011, 0.1, 0.5, 0.9, 1.0]))
    names = [next(k for k, v in masks.items() if v[i]) for i in range(7)]
    assert names == ["zero", "zero", "below_0.1", "0.1-0.5", "0.5-0.9", "above_0.9", "above_0.9"]
    assert sum(v.astype(int) for v in masks.values()).tolist() == [1] * 7


def test_chatter_counts_duty_sign_reversals() -> None:
    duty = np.array([0.5, -0.5, 0.0, -0.2, 0.3, 0.0, 0.3, 0.0, -0.1, 0.0])
    # signs skipping zeros: + − − + + − → reversals + to −, − to +, + to −
    assert duty_reversals(duty) == 3
    assert duty_reversals(duty, deadband=0.15) == 2  # the −0.1 no longer counts
    m = run(np.full(10, 0.5), np.full(10, 0.5), duty=duty)
    assert m["duty_reversals"] == 3 and m["chatter_per_s"] == pytest.approx(3 / 0.2)


def test_openings_per_minute() -> None:
    ops = np.zeros((3000, 2), dtype=int)  # 60 s
    ops[::100, 0] = 1  # 30 supply openings
    ops[::300, 1] = 1  # 10 exhaust openings
    m = run(np.full(3000, 0.5), np.full(3000, 0.5), openings=ops)
    assert (m["openings_supply"], m["openings_exhaust"], m["openings_total"]) == (30, 10, 40)
    assert m["openings_per_min"] == pytest.approx(40.0)
    single = run(np.full(3000, 0.5), np.full(3000, 0.5), openings=ops.sum(axis=1))
    assert single["openings_total"] == 40 and "openings_supply" not in single


def test_end_stop_time_counts_only_when_the_reference_is_elsewhere() -> None:
    r = np.array([0.5, 0.01, 0.03, 0.0, 0.9, 0.99, 0.5, 0.5])
    y = np.array([0.0, 0.0, 0.004, 0.0, 1.0, 1.0, 0.997, 0.5])
    # counted: 0 (r 0.5, y 0), 2 (r 0.03 > 0.02, y 0.004 <= 0.005), 4 (r 0.9, y 1), 6
    # not: 1 (r 0.01 within the margin), 3 (r 0), 5 (r 0.99 within the margin), 7 (y mid)
    m = run(r, y)
    assert m["end_stop_low_time_fraction"] == pytest.approx(2 / 8)
    assert m["end_stop_high_time_fraction"] == pytest.approx(2 / 8)
    assert m["end_stop_time_fraction"] == pytest.approx(4 / 8)
    assert (END_STOP_TOLERANCE, END_STOP_MARGIN) == (0.005, 0.02)


def test_thesis_windows_only_where_the_run_reaches_them() -> None:
    n = 90_000  # 1800 s, samples at 0.02 … 1800 s
    t = DT * np.arange(1, n + 1)
    r = np.full(n, 0.5)
    y = r - np.where((t >= 1260) & (t < 1360), 0.1, 0.0)
    m = run(r, y, windows=THESIS_WINDOWS_S)
    assert m["mean_rel_error_0-40s_pct"] == 0.0
    assert m["mean_rel_error_1260-1360s_pct"] == pytest.approx(20.0)  # 0.1 / max r 0.5
    assert m["mean_abs_error_1260-1360s_pct"] == pytest.approx(10.0)
    short = run(r[:30_000], y[:30_000], windows=THESIS_WINDOWS_S)  # 600 s
    assert np.isnan(short["mean_rel_error_1260-1360s_pct"])
    assert short["mean_rel_error_0-40s_pct"] == 0.0
    assert "mean_rel_error_0-40s_pct" not in run(r, y)


def test_all_zero_reference_leaves_the_thesis_ratios_undefined() -> None:
    m = run(np.zeros(5), np.full(5, 0.01))
    assert np.isnan(m["mean_rel_error_pct"]) and np.isnan(m["max_rel_error_pct"])
    assert m["mean_abs_error_pct"] == pytest.approx(1.0)


def test_trajectory_metrics_rejects_bad_arrays() -> None:
    with pytest.raises(ValueError, match="same number of samples"):
        trajectory_metrics(np.arange(3.0), np.zeros(3), np.zeros(3), np.zeros(2), np.zeros(3))
    with pytest.raises(ValueError, match="increasing"):
        trajectory_metrics(np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3))


def test_metrics_of_a_trajectory_skip_the_reset_sample() -> None:
    n = 6
    tr = Trajectory(
        time_s=np.arange(n) * DT,
        reference=np.array([0.9, 0.5, 0.5, 0.5, 0.5, 0.5]),
        position=np.array([0.0, 0.4, 0.5, 0.5, 0.5, 0.5]),
        action=np.array([0.0, 1.0, -1.0, 0.0, 0.0, 0.0]),
        supply_openings=np.array([0, 1, 0, 0, 0, 0]),
        exhaust_openings=np.array([0, 0, 1, 0, 0, 0]),
        seed=0,
        wall_time_s=0.0,
    )
    m = metrics_of(tr)
    assert m["samples"] == 5 and m["reference_max"] == 0.5
    assert m["mean_abs_error_pct"] == pytest.approx(2.0)
    assert (m["openings_supply"], m["openings_exhaust"], m["duty_reversals"]) == (1, 1, 1)
