"""Fast per-period simulation of a bench log: one numba call over all its periods.

Row k of a log is measured at the start of period k, before ``duties[k]`` acts, so the
simulated state at row 0 is the initial state and the last row's duties are not used.
The periods run through :class:`pneumo_env.physics.run.PlantRunner` (one numba loop,
failures raised as :class:`~pneumo_env.physics.run.PlantError`).
"""

from __future__ import annotations

import numpy as np

from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.physics.run import PlantError, PlantRunner
from pneumo_env.plant import rest_state

__all__ = ["PlantError", "initial_state", "simulate_log", "simulate_log_array"]


def simulate_log_array(p: np.ndarray, duties: np.ndarray, y0: np.ndarray) -> np.ndarray:
    """(n, N_STATE) states at the start of every logged period, from a parameter vector.

    Args:
        p: parameter vector (layout.N_PARAMS).
        duties: (n, 2) supply and exhaust duties of the log's rows.
        y0: state at row 0 (not modified).

    Raises:
        PlantError: the integrator failed (its ``period`` is the log row that failed).
    """
    duties = np.ascontiguousarray(duties, dtype=np.float64)
    states = np.empty((len(duties), L.N_STATE))
    y = np.array(y0, dtype=np.float64)
    states[0] = y
    if len(duties) > 1:
        states[1:], _, _ = PlantRunner(p).run(y, duties[:-1])
    return states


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
    return simulate_log_array(params.to_array(), duties, y0)
