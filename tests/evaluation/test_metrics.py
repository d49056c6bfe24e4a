"""(4.1), (4.2), RMS and step-response metrics on hand-made arrays."""

from __future__ import annotations

import numpy as np
import pytest

from pneumo_env.evaluation.metrics import (
    max_relative_error,
    mean_relative_error,
    rms_error,
    step_response,
    window_slice,
)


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
