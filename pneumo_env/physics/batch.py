"""Batch kernels for the vector env: N plants per call, built on ``integrator.step_period``."""

from __future__ import annotations

import numpy as np
from numba import njit

from pneumo_env.physics.integrator import N_TRACE_COLS, step_period


@njit(cache=True, error_model="numpy")
def step_batch_masked(ys, ps, duties, counts, active):
    """Advance the plants with ``active[n]`` one period each; leave the others untouched.

    Args:
        ys: (N, N_STATE) states, updated in place for the active plants.
        ps: (N, N_PARAMS) parameter vectors.
        duties: (N, 2) supply and exhaust duties in [0, 1].
        counts: (N, 2) int64, overwritten with each plant's openings (0 for inactive ones).
        active: (N,) bool, the plants to step (an autoresetting sub-env is skipped).

    Returns:
        The worst status over the stepped plants (0 if all stepped), and through
        ``counts`` the openings.
    """
    trace = np.empty((0, N_TRACE_COLS))
    ntrace = np.zeros(1, dtype=np.int64)
    worst = 0
    for n in range(ys.shape[0]):
        counts[n, 0] = 0
        counts[n, 1] = 0
        if not active[n]:
            continue
        r = step_period(ys[n], ps[n], duties[n, 0], duties[n, 1], counts[n], trace, ntrace)
        if r < 0 and -r > worst:
            worst = -r
    return worst


@njit(cache=True, error_model="numpy")
def step_batch(ys, ps, duties, counts):
    """Advance all N plants one period each (``step_batch_masked`` with every plant active)."""
    return step_batch_masked(ys, ps, duties, counts, np.ones(ys.shape[0], dtype=np.bool_))
