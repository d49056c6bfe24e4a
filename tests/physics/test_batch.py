"""The batch kernels equal per-plant ``step_period`` calls bit for bit, for any thread count."""

from __future__ import annotations

import os
import sys

import numba
import numpy as np
import pytest

from pneumo_env.params import PlantParams
from pneumo_env.physics import batch
from pneumo_env.physics.batch import (
    get_batch_threads,
    set_batch_threads,
    step_batch,
    step_batch_masked,
    step_batch_parallel,
    step_batch_serial,
)
from pneumo_env.physics.borrow import borrowed
from pneumo_env.physics.integrator import (
    N_TRACE_COLS,
    N_WORK_COLS,
    N_WORK_ROWS,
    STATUS_NONFINITE,
    step_period,
    step_period_ws,
)
from pneumo_env.physics.layout import N_MODES
from pneumo_env.physics.reference_solver import random_duty_sequence
from pneumo_env.plant import rest_state

MAX_THREADS = numba.config.NUMBA_NUM_THREADS
needs_two_threads = pytest.mark.skipif(MAX_THREADS < 2, reason="NUMBA_NUM_THREADS < 2")


@pytest.fixture(autouse=True)
def _default_threads():
    """Every test starts and ends with the process default (all threads)."""
    set_batch_threads(None)
    yield
    set_batch_threads(None)


def _plants(n: int) -> tuple[np.ndarray, np.ndarray]:
    params = PlantParams()
    stroke = params.cylinder.stroke_m
    ys = np.array([rest_state(params, x * stroke) for x in np.linspace(0.1, 0.9, n)])
    return ys, np.tile(params.to_array(), (n, 1))


def _random_duties(n_plants: int, periods: int, seed: int) -> np.ndarray:
    """(periods, plants, 2) harsh random duties, each plant with its own generator."""
    rngs = [np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(n_plants)]
    return np.stack([random_duty_sequence(r, periods) for r in rngs], axis=1)


def _run_parallel(threads: int, ys, ps, duties, counts, active, status) -> int:
    """The threaded kernel itself with ``threads`` threads (also for 1, which the
    dispatcher would send to the serial kernel)."""
    previous = numba.get_num_threads()
    numba.set_num_threads(threads)
    try:
        return step_batch_parallel(ys, ps, duties, counts, active, status)
    finally:
        numba.set_num_threads(previous)


def _alone(ys, ps, duties, masks):
    """Reference: every plant stepped alone with ``step_period``; final states and the
    openings summed over the periods."""
    ys = ys.copy()
    total = np.zeros((ys.shape[0], 2), np.int64)
    trace, ntrace = np.empty((0, N_TRACE_COLS)), np.zeros(1, np.int64)
    for k in range(duties.shape[0]):
        for i in np.flatnonzero(masks[k]):
            c = np.zeros(2, np.int64)
            assert step_period(ys[i], ps[i], *duties[k, i], c, trace, ntrace) >= 0
            total[i] += c
    return ys, total


@pytest.mark.parametrize("kernel", ["serial", "parallel-1", "parallel-2", "dispatch"])
def test_random_duties_16_plants_50_periods_equal_stepping_each_plant_alone(kernel) -> None:
    """States and opening counts bit for bit equal to ``step_period`` per plant, with a
    mask that skips a changing third of the plants (autoresetting sub-envs)."""
    if kernel == "parallel-2" and MAX_THREADS < 2:
        pytest.skip("NUMBA_NUM_THREADS < 2")
    n, periods = 16, 50
    ys0, ps = _plants(n)
    duties = _random_duties(n, periods, seed=11)
    masks = np.random.default_rng(12).random((periods, n)) > 0.3
    masks[:10] = True  # the first periods with every plant active
    expected_ys, expected_counts = _alone(ys0, ps, duties, masks)

    ys = ys0.copy()
    counts = np.full((n, 2), -5, np.int64)
    status = np.full(n, -5, np.int64)
    total = np.zeros((n, 2), np.int64)
    for k in range(periods):
        args = (ys, ps, duties[k], counts, masks[k], status)
        if kernel == "serial":
            worst = step_batch_serial(*args)
        elif kernel == "dispatch":
            worst = step_batch_masked(*args)
        else:
            worst = _run_parallel(int(kernel[-1]), *args)
        assert worst == 0
        np.testing.assert_array_equal(status, 0)
        np.testing.assert_array_equal(counts[~masks[k]], 0)  # skipped plants report none
        total += counts
    np.testing.assert_array_equal(ys, expected_ys)
    np.testing.assert_array_equal(total, expected_counts)
    assert total.sum() > 50, "the workload must open the valves"


@needs_two_threads
def test_one_and_two_threads_give_the_same_bits_through_threads_argument() -> None:
    n, periods = 16, 50
    ys0, ps = _plants(n)
    duties = _random_duties(n, periods, seed=3)
    active = np.ones(n, np.bool_)
    finals = []
    for threads in (1, 2):
        ys = ys0.copy()
        counts = np.zeros((n, 2), np.int64)
        total = np.zeros((n, 2), np.int64)
        for k in range(periods):
            assert step_batch_masked(ys, ps, duties[k], counts, active, threads=threads) == 0
            total += counts
        finals.append((ys, total))
    np.testing.assert_array_equal(finals[0][0], finals[1][0])
    np.testing.assert_array_equal(finals[0][1], finals[1][1])
    assert not np.array_equal(finals[0][0], ys0), "the plants must have moved"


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


@pytest.mark.parametrize("threads", [1, 2])
def test_status_names_the_plant_that_failed(threads) -> None:
    if threads > MAX_THREADS:
        pytest.skip("NUMBA_NUM_THREADS < 2")
    ys, ps = _plants(5)
    ys[3, :] = np.nan
    counts = np.zeros((5, 2), np.int64)
    status = np.full(5, -1, np.int64)
    duties = np.full((5, 2), 0.5)
    active = np.ones(5, np.bool_)
    worst = step_batch_masked(ys, ps, duties, counts, active, status, threads=threads)
    assert worst == STATUS_NONFINITE
    np.testing.assert_array_equal(status, [0, 0, 0, STATUS_NONFINITE, 0])
    status[:] = -1
    assert _run_parallel(threads, ys, ps, duties, counts, active, status) == STATUS_NONFINITE
    np.testing.assert_array_equal(status, [0, 0, 0, STATUS_NONFINITE, 0])
    # masked out: not stepped, no failure
    active[3] = False
    assert step_batch_masked(ys, ps, duties, counts, active, status, threads=threads) == 0
    np.testing.assert_array_equal(status, 0)


@pytest.mark.parametrize("bad", [0, -1, MAX_THREADS + 1, 1.5, True, "2"])
def test_thread_count_out_of_range_raises(bad) -> None:
    ys, ps = _plants(2)
    args = (ys, ps, np.zeros((2, 2)), np.zeros((2, 2), np.int64), np.ones(2, np.bool_))
    message = rf"threads=.*allowed range \[1, {MAX_THREADS}\]"
    with pytest.raises(ValueError, match=message):
        set_batch_threads(bad)
    with pytest.raises(ValueError, match=message):
        step_batch_masked(*args, threads=bad)
    assert get_batch_threads() == MAX_THREADS  # a rejected value changes nothing


def test_thread_default_is_settable_and_leaves_numba_setting_alone() -> None:
    assert get_batch_threads() == MAX_THREADS  # None: all of numba's threads
    set_batch_threads(1)
    assert get_batch_threads() == 1
    set_batch_threads(MAX_THREADS)
    assert get_batch_threads() == MAX_THREADS
    before = numba.get_num_threads()
    ys, ps = _plants(4)
    step_batch(ys, ps, np.full((4, 2), 0.5), np.zeros((4, 2), np.int64), threads=1)
    step_batch(ys, ps, np.full((4, 2), 0.5), np.zeros((4, 2), np.int64), threads=MAX_THREADS)
    assert numba.get_num_threads() == before


def test_wrong_shapes_raise_naming_the_array() -> None:
    ys, ps = _plants(3)
    counts = np.zeros((3, 2), np.int64)
    with pytest.raises(ValueError, match=r"status has shape \(2,\).*expected shape \(3,\)"):
        step_batch(ys, ps, np.zeros((3, 2)), counts, status=np.zeros(2, np.int64))
    with pytest.raises(ValueError, match=r"counts has shape \(3, 2\) and dtype int32"):
        step_batch(ys, ps, np.zeros((3, 2)), counts.astype(np.int32))
    with pytest.raises(ValueError, match=r"ps has shape \(2, "):
        step_batch(ys, ps[:2], np.zeros((3, 2)), counts)


def test_step_period_ws_equals_step_period_whatever_the_workspace_held() -> None:
    ys, ps = _plants(2)
    y1, y2 = ys[0].copy(), ys[0].copy()
    c1, c2 = np.zeros(2, np.int64), np.zeros(2, np.int64)
    trace, ntrace = np.empty((0, N_TRACE_COLS)), np.zeros(1, np.int64)
    work = np.full((N_WORK_ROWS, N_WORK_COLS), np.nan)  # garbage from a previous use
    modes = np.full(N_MODES, 9, np.int64)
    duties = _random_duties(1, 40, seed=5)[:, 0]
    for ds, de in duties:
        s1 = step_period(y1, ps[0], ds, de, c1, trace, ntrace)
        s2 = step_period_ws(y2, ps[0], ds, de, c2, trace, ntrace, work, modes)
        assert s1 == s2 >= 0
        np.testing.assert_array_equal(y1, y2)
        np.testing.assert_array_equal(c1, c2)
        work[:] = np.inf
    with pytest.raises(ValueError, match="work must be"):
        step_period_ws(y2, ps[0], 0.5, 0.0, c2, trace, ntrace, work[:, :5], modes)


def test_borrowed_view_shares_the_data_and_references_are_balanced() -> None:
    """A borrowed view writes through to its array; after many periods no reference to
    the caller's arrays is leaked or dropped, and NRT frees what it allocated."""

    @numba.njit
    def write_through(a):
        v = borrowed(a)
        v[1] = 42.0
        return v.shape[0]

    a = np.zeros(3)
    assert write_through(a) == 3 and a[1] == 42.0
    ys, ps = _plants(1)
    y, p = ys[0].copy(), ps[0].copy()
    counts, trace, ntrace = (
        np.zeros(2, np.int64),
        np.empty((0, N_TRACE_COLS)),
        np.zeros(1, np.int64),
    )
    step_period(y, p, 0.5, 0.5, counts, trace, ntrace)  # compiled before counting
    refs = [sys.getrefcount(x) for x in (y, p, counts, trace, ntrace)]
    nrt = pytest.importorskip("numba.core.runtime._nrt_python")
    from numba.core.runtime import rtsys

    nrt.memsys_enable_stats()
    try:
        before = rtsys.get_allocation_stats()
        for ds, de in _random_duties(1, 30, seed=8)[:, 0]:
            assert step_period(y, p, ds, de, counts, trace, ntrace) >= 0
        after = rtsys.get_allocation_stats()
    finally:
        nrt.memsys_disable_stats()
    assert [sys.getrefcount(x) for x in (y, p, counts, trace, ntrace)] == refs
    assert after.alloc - before.alloc == after.free - before.free > 0
    assert after.mi_alloc - before.mi_alloc == after.mi_free - before.mi_free


@needs_two_threads
@pytest.mark.skipif(not hasattr(os, "fork"), reason="needs os.fork")
def test_forked_child_of_a_threaded_parent_still_steps() -> None:
    """numba kills a forked child that launches a GNU OpenMP region; the dispatcher
    sends such a child to the serial kernel, with the same results."""
    n = 4
    ys, ps = _plants(n)
    duties = np.full((n, 2), 0.4)
    counts = np.zeros((n, 2), np.int64)
    step_batch(ys.copy(), ps, duties, counts, threads=2)  # the thread pool is running
    assert batch._threaded_pid == os.getpid()
    expected = ys.copy()
    step_batch(expected, ps, duties, counts, threads=1)
    pid = os.fork()
    if pid == 0:  # child: exit 0 only if the threaded request gives the right states
        code = 1
        try:
            step_batch(ys, ps, duties, counts, threads=2)
            code = 0 if np.array_equal(ys, expected) else 2
        finally:
            os._exit(code)
    _, wait_status = os.waitpid(pid, 0)
    assert os.waitstatus_to_exitcode(wait_status) == 0


@pytest.mark.parametrize("threads", [1, MAX_THREADS])
def test_no_active_plant_and_no_plant_step_nothing(threads) -> None:
    ys, ps = _plants(3)
    before = ys.copy()
    counts = np.full((3, 2), 4, np.int64)
    status = np.full(3, 4, np.int64)
    inactive = np.zeros(3, np.bool_)
    duties = np.full((3, 2), 0.7)
    assert step_batch_masked(ys, ps, duties, counts, inactive, status, threads=threads) == 0
    np.testing.assert_array_equal(ys, before)
    np.testing.assert_array_equal(counts, 0)
    np.testing.assert_array_equal(status, 0)
    empty = np.zeros((0, 2))
    assert step_batch(ys[:0], ps[:0], empty, counts[:0], threads=threads) == 0
