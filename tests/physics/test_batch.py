"""The masked batch kernel equals per-plant ``step_period`` calls and skips masked plants."""

from __future__ import annotations

import numpy as np

from pneumo_env.params import PlantParams
from pneumo_env.physics.batch import step_batch, step_batch_masked
from pneumo_env.physics.integrator import N_TRACE_COLS, step_period
from pneumo_env.plant import rest_state


def _plants(n: int) -> tuple[np.ndarray, np.ndarray]:
    params = PlantParams()
    stroke = params.cylinder.stroke_m
    ys = np.array([rest_state(params, x * stroke) for x in np.linspace(0.1, 0.9, n)])
    return ys, np.tile(params.to_array(), (n, 1))


def test_masked_step_equals_step_period_and_skips_inactive() -> None:
    n = 5
    ys, ps = _plants(n)
    duties = np.array([[0.7, 0.0], [0.0, 0.4], [1.0, 0.0], [0.0, 0.0], [0.3, 0.6]])
    active = np.array([True, False, True, True, False])
    counts = np.full((n, 2), 7, np.int64)
    expected = ys.copy()
    expected_counts = np.zeros((n, 2), np.int64)
    trace, ntrace = np.empty((0, N_TRACE_COLS)), np.zeros(1, np.int64)
    before = ys.copy()
    for _ in range(4):
        for i in np.flatnonzero(active):
            expected_counts[i] = 0
            step_period(expected[i], ps[i], *duties[i], expected_counts[i], trace, ntrace)
        assert step_batch_masked(ys, ps, duties, counts, active) == 0
        np.testing.assert_array_equal(ys, expected)
        np.testing.assert_array_equal(counts, expected_counts)
    np.testing.assert_array_equal(ys[~active], before[~active])


def test_all_active_equals_step_batch() -> None:
    ys, ps = _plants(4)
    twin = ys.copy()
    duties = np.random.default_rng(0).uniform(0.0, 1.0, (4, 2))
    c1, c2 = np.zeros((4, 2), np.int64), np.zeros((4, 2), np.int64)
    for _ in range(3):
        s1 = step_batch_masked(ys, ps, duties, c1, np.ones(4, np.bool_))
        s2 = step_batch(twin, ps, duties, c2)
        assert s1 == s2 == 0
        np.testing.assert_array_equal(ys, twin)
        np.testing.assert_array_equal(c1, c2)


def test_failure_status_is_reported() -> None:
    ys, ps = _plants(2)
    ys[1, :] = np.nan
    counts = np.zeros((2, 2), np.int64)
    assert step_batch_masked(ys, ps, np.zeros((2, 2)), counts, np.ones(2, np.bool_)) > 0
    ys, ps = _plants(2)
    ys[1, :] = np.nan  # masked out: not stepped, no failure
    assert step_batch_masked(ys, ps, np.zeros((2, 2)), counts, np.array([True, False])) == 0
