"""Observation layout shared by the single and the vector env: bounds, privileged entries."""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces

from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L

PRIVILEGED_LOW = (-0.5, -0.1, -1.0, -0.5, -0.5, -1.0, -1.0)
PRIVILEGED_HIGH = (1.5, 1.1, 1.0, 1.5, 1.5, 2.0, 2.0)


def observation_bounds(
    action_space: spaces.Box, include_coil_resistance: bool, history: int, privileged: bool
) -> tuple[np.ndarray, np.ndarray]:
    """Low and high float32 bounds of the observation, in the order of the env's table."""
    alo, ahi = action_space.low.tolist(), action_space.high.tolist()
    low = [-0.25, 0.0, -1.25, *alo]
    high = [1.25, 1.0, 1.25, *ahi]
    if include_coil_resistance:
        low += [0.0, 0.0]
        high += [3.0, 3.0]
    low += [-0.25] * history + alo * history
    high += [1.25] * history + ahi * history
    if privileged:
        low += PRIVILEGED_LOW
        high += PRIVILEGED_HIGH
    return np.array(low, np.float32), np.array(high, np.float32)


def history_start(action_dim: int, include_coil_resistance: bool) -> int:
    """Index of the first history entry (the measured position of step t−1) in the layout of
    :func:`observation_bounds`: position, reference, error, previous action, coil pair."""
    return 3 + action_dim + (2 if include_coil_resistance else 0)


def privileged_constants(b: PlantParams) -> tuple[float, ...]:
    """(P_atm, P_sup − P_atm, stroke, period, supply and exhaust plunger stroke, V/R_0 of each)."""
    return (
        b.atmospheric_pressure_pa,
        b.supply_pressure_pa - b.atmospheric_pressure_pa,
        b.cylinder.stroke_m,
        b.period_s,
        b.supply.stroke_m,
        b.exhaust.stroke_m,
        b.pwm_voltage_v / b.supply.coil_resistance_ohm,
        b.pwm_voltage_v / b.exhaust.coil_resistance_ohm,
    )


def privileged_observation(y: Any, c: tuple[float, ...]) -> list[Any]:
    """The 7 privileged entries from a state ``y`` (floats, or columns of a batch ``ys.T``).

    Args:
        y: indexable by the :mod:`~pneumo_env.physics.layout` state indices.
        c: :func:`privileged_constants` of the base parameters.
    """
    p_atm, p_span, stroke, period, sup_stroke, exh_stroke, i_sup, i_exh = c
    return [
        (y[L.P_CYL] - p_atm) / p_span,
        y[L.X_CYL] / stroke,
        y[L.V_CYL] * period / stroke,
        y[L.X_SUP] / sup_stroke,
        y[L.X_EXH] / exh_stroke,
        y[L.I_SUP] / i_sup,
        y[L.I_EXH] / i_exh,
    ]
