"""A sequence of PWM periods of one plant in one numba call (no Python per period)."""

import numpy as np
from numba import njit

from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import step_period


@njit(cache=True, error_model="numpy")
def step_periods(y, p, duties, states_out, openings_out, done):
    """Advance ``y`` in place through ``duties[k]``, k = 0 … n−1, one PWM period each.

    Args:
        y: state vector (layout.N_STATE), updated in place.
        p: parameter vector (layout.N_PARAMS).
        duties: (n, 2) supply and exhaust duties in [0, 1].
        states_out: (n, N_STATE), row k = state at the end of period k.
        openings_out: (n, 2) int64, row k = openings of each valve in period k.
        done: int64[1], set to the number of periods completed (n on success, else
            the index of the period that failed; ``y`` is then that period's partial state).

    Returns:
        Substeps taken over all periods (>= 0), or −STATUS_* of the failed period
        (the convention of :mod:`pneumo_env.physics.run`).
    """
    trace = np.empty((0, L.N_TRACE_COLS))
    ntrace = np.zeros(1, dtype=np.int64)
    counts = np.zeros(L.N_VALVES, dtype=np.int64)
    total = 0
    for k in range(duties.shape[0]):
        counts[0] = 0
        counts[1] = 0
        n = step_period(y, p, duties[k, 0], duties[k, 1], counts, trace, ntrace)
        if n < 0:
            done[0] = k
            return n
        total += n
        states_out[k, :] = y
        openings_out[k, 0] = counts[0]
        openings_out[k, 1] = counts[1]
    done[0] = duties.shape[0]
    return total
