"""Batch kernels for the vector env: N independent plants per call, stepped in parallel threads.

The plants of a batch share nothing (each has its own state, parameters, duties, counts
and workspace), so the batch is a ``prange`` loop over plants, each plant advanced by
:func:`~pneumo_env.physics.integrator.step_period_ws` exactly as a single plant would be:
the results are bit for bit those of stepping every plant alone with ``step_period``, for
any number of threads. The kernels release the GIL (``nogil``), and the worker threads
never need it.

Threads: by default all ``numba.config.NUMBA_NUM_THREADS`` threads (one per core unless
the environment variable ``NUMBA_NUM_THREADS`` says otherwise). Choose the number per call
(``threads=``) or for the process (:func:`set_batch_threads`). One thread runs the serial
kernel, which never starts numba's thread pool. A process forked after the threaded kernel
ran (e.g. a ``multiprocessing`` "fork" worker) uses the serial kernel as well: numba kills
a forked child that launches a GNU OpenMP parallel region.
"""

from __future__ import annotations

import os

import numba
import numpy as np
from numba import njit, prange

from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import N_TRACE_COLS, N_WORK_COLS, N_WORK_ROWS, step_period_ws

_threads: int | None = None  # process default; None = numba.config.NUMBA_NUM_THREADS
_threaded_pid: int | None = None  # pid of the process that started the thread pool


def check_threads(threads: object) -> int:
    """``threads`` as an int in [1, NUMBA_NUM_THREADS], or ValueError naming the range."""
    limit = numba.config.NUMBA_NUM_THREADS
    if isinstance(threads, bool) or not isinstance(threads, int | np.integer):
        raise ValueError(f"threads={threads!r} is not an integer; allowed range [1, {limit}]")
    if not 1 <= threads <= limit:
        raise ValueError(
            f"threads={threads!r} is outside the allowed range [1, {limit}] "
            f"(numba.config.NUMBA_NUM_THREADS = {limit}; set the environment variable "
            "NUMBA_NUM_THREADS before importing numba to allow more)"
        )
    return int(threads)


def set_batch_threads(threads: int | None) -> None:
    """Set the process-wide default number of threads of the batch kernels.

    Args:
        threads: 1 ... ``numba.config.NUMBA_NUM_THREADS``, or None for all of them.

    Raises:
        ValueError: ``threads`` is not an integer in that range.
    """
    global _threads
    _threads = None if threads is None else check_threads(threads)


def _check_batch(ys, ps, duties, counts, active, status) -> None:
    """Shapes and dtypes the kernels rely on (they do no bounds checking): ValueError if not."""
    n = ys.shape[0] if ys.ndim == 2 else -1
    expected = {
        "ys": (ys, (n, L.N_STATE), np.float64),
        "ps": (ps, (n, L.N_PARAMS), np.float64),
        "duties": (duties, (n, 2), np.float64),
        "counts": (counts, (n, 2), np.int64),
        "active": (active, (n,), np.bool_),
        "status": (status, (n,), np.int64),
    }
    for name, (a, shape, dtype) in expected.items():
        if a.shape != shape or a.dtype != dtype:
            raise ValueError(
                f"{name} has shape {a.shape} and dtype {a.dtype}; expected shape {shape} "
                f"and dtype {np.dtype(dtype)} (N = {n} plants)"
            )


def get_batch_threads() -> int:
    """The default number of threads of the batch kernels (see :func:`set_batch_threads`)."""
    return numba.config.NUMBA_NUM_THREADS if _threads is None else _threads


@njit(cache=True, error_model="numpy")
def _step_plant(n, ys, ps, duties, counts, active, status, work, modes, trace, ntrace):
    """Advance plant ``n`` one period if it is active; its status (0 or STATUS_*) in ``status``."""
    counts[n, 0] = 0
    counts[n, 1] = 0
    status[n] = 0
    if not active[n]:
        return
    r = step_period_ws(
        ys[n], ps[n], duties[n, 0], duties[n, 1], counts[n], trace, ntrace, work[n], modes[n]
    )
    if r < 0:
        status[n] = -r


@njit(cache=True, error_model="numpy")
def _worst(status):
    worst = 0
    for n in range(status.shape[0]):
        if status[n] > worst:
            worst = status[n]
    return worst


@njit(cache=True, error_model="numpy", nogil=True)
def step_batch_serial(ys, ps, duties, counts, active, status):
    """Advance the plants with ``active[n]`` one period each, one after the other.

    Args:
        ys: (N, N_STATE) float64 states, updated in place for the active plants.
        ps: (N, N_PARAMS) float64 parameter vectors.
        duties: (N, 2) float64 supply and exhaust duties in [0, 1].
        counts: (N, 2) int64, overwritten with each plant's openings (0 for inactive ones).
        active: (N,) bool, the plants to step (an autoresetting sub-env is skipped).
        status: (N,) int64, overwritten with each plant's status: 0, or the
            ``integrator.STATUS_*`` code of its failure (0 for inactive plants).

    Returns:
        The worst status over the plants (0 if all stepped).
    """
    work = np.empty((ys.shape[0], N_WORK_ROWS, N_WORK_COLS))
    modes = np.empty((ys.shape[0], L.N_MODES), dtype=np.int64)
    trace = np.empty((0, N_TRACE_COLS))  # no rows: never written, shared by all plants
    ntrace = np.zeros(1, dtype=np.int64)
    for n in range(ys.shape[0]):
        _step_plant(n, ys, ps, duties, counts, active, status, work, modes, trace, ntrace)
    return _worst(status)


@njit(cache=True, error_model="numpy", nogil=True, parallel=True)
def step_batch_parallel(ys, ps, duties, counts, active, status):
    """:func:`step_batch_serial` with the plants spread over ``numba.get_num_threads()`` threads."""
    work = np.empty((ys.shape[0], N_WORK_ROWS, N_WORK_COLS))
    modes = np.empty((ys.shape[0], L.N_MODES), dtype=np.int64)
    trace = np.empty((0, N_TRACE_COLS))  # no rows: never written, shared by all plants
    ntrace = np.zeros(1, dtype=np.int64)
    for n in prange(ys.shape[0]):
        _step_plant(n, ys, ps, duties, counts, active, status, work, modes, trace, ntrace)
    return _worst(status)


def step_batch_masked(
    ys: np.ndarray,
    ps: np.ndarray,
    duties: np.ndarray,
    counts: np.ndarray,
    active: np.ndarray,
    status: np.ndarray | None = None,
    threads: int | None = None,
) -> int:
    """Advance the plants with ``active[n]`` one period each; leave the others untouched.

    Args:
        ys, ps, duties, counts, active: as :func:`step_batch_serial`.
        status: (N,) int64 array to receive each plant's status (0 or ``STATUS_*``), so
            that the caller can name the plant that failed; None to ignore.
        threads: threads to use (1 ... NUMBA_NUM_THREADS); None for
            :func:`get_batch_threads`. The result does not depend on it.

    Returns:
        The worst status over the stepped plants (0 if all stepped), and through
        ``counts`` the openings.

    Raises:
        ValueError: ``threads`` is out of range, or an array has the wrong shape or dtype.
    """
    global _threaded_pid
    threads = get_batch_threads() if threads is None else check_threads(threads)
    if status is None:
        status = np.empty(ys.shape[0], dtype=np.int64)
    _check_batch(ys, ps, duties, counts, active, status)
    threads = max(1, min(threads, ys.shape[0]))  # a thread without a plant would only wait
    pid = os.getpid()
    if threads == 1 or (_threaded_pid is not None and _threaded_pid != pid):
        return step_batch_serial(ys, ps, duties, counts, active, status)
    _threaded_pid = pid
    previous = numba.get_num_threads()  # the calling thread's setting, restored below
    numba.set_num_threads(threads)
    try:
        return step_batch_parallel(ys, ps, duties, counts, active, status)
    finally:
        numba.set_num_threads(previous)


def step_batch(
    ys: np.ndarray,
    ps: np.ndarray,
    duties: np.ndarray,
    counts: np.ndarray,
    status: np.ndarray | None = None,
    threads: int | None = None,
) -> int:
    """Advance all N plants one period each (:func:`step_batch_masked`, every plant active)."""
    active = np.ones(ys.shape[0], dtype=np.bool_)
    return step_batch_masked(ys, ps, duties, counts, active, status, threads)
