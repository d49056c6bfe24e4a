"""Fast per-period simulation of a bench log: one numba loop over ``step_period``."""

from __future__ import annotations

import numpy as np
from numba import njit

from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import N_TRACE_COLS, step_period
from pneumo_env.plant import PlantError, rest_state


@njit(cache=True)
def run_periods(p, duties, y, states_out):
    """Apply ``duties[k]`` for k = 0..n−2 from state ``y``; ``states_out[k]`` = state at t_k.

    Row k of a log is measured at the start of period k, before ``duties[k]`` acts, so
    ``states_out[0]`` is the initial state and the last row's duties are not used.

    Args:
        p: parameter vector (layout.N_PARAMS).
        duties: (n, 2) float64 supply and exhaust duties.
        y: initial state (layout.N_STATE), advanced in place to t_{n−1}.
        states_out: (n, layout.N_STATE) output.

    Returns:
        −1 on success, else the period index at which the integrator failed.
    """
    counts = np.zeros(2, dtype=np.int64)
    ntrace = np.zeros(1, dtype=np.int64)
    trace = np.empty((0, N_TRACE_COLS))
    n = duties.shape[0]
    states_out[0, :] = y
    for k in range(n - 1):
        status = step_period(y, p, duties[k, 0], duties[k, 1], counts, trace, ntrace)
        if status < 0:
            return k
        states_out[k + 1, :] = y
    return -1


def initial_state(
    params: PlantParams, position_m: float, pressure_pa: float | None = None
) -> np.ndarray:
    """Rest state at the first logged position (clipped into the stroke).

    Without a measured pressure the pressure balances the spring at that position
    (:func:`pneumo_env.plant.rest_state`); logs from :mod:`.generator` start with the
    exhaust valve held open, which makes the state at the end of that preamble exact.
    """
    x = float(np.clip(position_m, 0.0, params.cylinder.stroke_m))
    if pressure_pa is not None:
        pressure_pa = float(np.clip(pressure_pa, 1.0, params.supply_pressure_pa))
    return rest_state(params, x, pressure_pa)


def simulate_log(params: PlantParams, duties: np.ndarray, y0: np.ndarray) -> np.ndarray:
    """(n, N_STATE) states at the start of every logged period.

    Raises:
        PlantError: the integrator failed.
    """
    duties = np.ascontiguousarray(duties, dtype=np.float64)
    states = np.empty((len(duties), L.N_STATE))
    k = run_periods(params.to_array(), duties, np.array(y0, dtype=np.float64), states)
    if k >= 0:
        raise PlantError(f"integrator failed in period {k} (duties {duties[k].tolist()})")
    return states
