"""Plant states built from the parameter vector alone (no parameter objects).

The physics layer knows the plant only through the flat parameter vector of
:mod:`pneumo_env.physics.layout`, so a state at rest is built from it here;
:func:`pneumo_env.plant.rest_state` validates its arguments and calls this.
"""

from __future__ import annotations

import numpy as np

from pneumo_env.physics import layout as L


def spring_balance_pressure(p: np.ndarray, position_m: float) -> float:
    """P = P_atm + (k_cyl·x + F_cylpld)/A_cyl [Pa]: (2.23) at rest with zero friction."""
    return p[L.PC_P_ATM] + (p[L.PC_K_CYL] * position_m + p[L.PC_F_CYL_PRELOAD]) / p[L.PC_A_CYL]


def rest_state(p: np.ndarray, position_m: float = 0.0, pressure_pa: float | None = None):
    """A state at rest: coils dead, plungers seated and armed, piston held at ``position_m``.

    Args:
        p: parameter vector (layout.N_PARAMS).
        position_m: piston position [m]; not checked here.
        pressure_pa: cylinder pressure [Pa, absolute]; default the spring balance
            pressure at ``position_m`` (:func:`spring_balance_pressure`).

    Returns:
        float64[layout.N_STATE]; the gas is at the air temperature.
    """
    if pressure_pa is None:
        pressure_pa = spring_balance_pressure(p, position_m)
    y = np.zeros(L.N_STATE)
    y[L.X_CYL] = position_m
    y[L.P_CYL] = pressure_pa
    y[L.T_GAS] = p[L.PC_T_AIR]
    for k in range(L.N_VALVES):
        y[L.VALVE_ARMED[k]] = 1.0
    return y
