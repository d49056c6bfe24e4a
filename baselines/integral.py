"""The thesis's I-part (6.3.3), shared by the PID and the fuzzy-I controller.

The sum of (6.4) is only updated while the error is outside the tolerance and inside an
outer limit (a steady-state error the proportional part cannot open a valve for, Figure
6.2); anywhere else it is reset to zero, because the plant is integrating (5.4) and a held
integral would keep a valve pulsing at zero error. Anti-windup: while the commanded duty is
saturated in the direction of the error, the sum is not increased (conditional integration).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from baselines.base import check_field


@dataclass(frozen=True, slots=True)
class IntegralConfig:
    """Gains and limits of the I-part; errors in fractions of stroke."""

    tolerance: float = 0.005
    """|e| at or below which the sum is reset to zero [fraction of stroke]."""
    outer_limit: float = 0.04
    """|e| above which the sum is reset (the proportional part handles it) [fraction]."""
    gain_supply: float = 2.0
    """K/T_i of (6.4) while e > 0 [1/s per fraction of stroke]."""
    gain_exhaust: float = 2.0
    """K/T_i of (6.4) while e < 0 [1/s per fraction of stroke]."""

    def __post_init__(self) -> None:
        o = "IntegralConfig"
        check_field(o, "tolerance", self.tolerance, 0.0, 1.0)
        check_field(o, "outer_limit", self.outer_limit, self.tolerance, 1.25)
        check_field(o, "gain_supply", self.gain_supply, 0.0, 1e4)
        check_field(o, "gain_exhaust", self.gain_exhaust, 0.0, 1e4)


TOLERANCE, OUTER_LIMIT, GAIN_SUPPLY, GAIN_EXHAUST = range(4)
"""Positions in the vector :func:`integral_vector` builds for the kernels."""


def integral_vector(config: IntegralConfig) -> np.ndarray:
    """The I-part's config as a float64 vector (positions TOLERANCE … GAIN_EXHAUST)."""
    c = config
    return np.array([c.tolerance, c.outer_limit, c.gain_supply, c.gain_exhaust], dtype=np.float64)


@njit(cache=True, error_model="numpy")
def saturation_sign(u: float) -> int:
    """+1/−1 if the duty ``u`` was saturated at +1/−1, else 0 (anti-windup)."""
    return 1 if u >= 1.0 else (-1 if u <= -1.0 else 0)


@njit(cache=True, error_model="numpy")
def integral_update(total, error, saturated_sign, sample_time_s, ic):
    """One PWM period of the I-part of (6.4) for one environment.

    Args:
        total: the sum Σ e_k·T_S so far.
        error: e_n [fraction of stroke].
        saturated_sign: :func:`saturation_sign` of the previous command.
        sample_time_s: T_S of (6.4) [s], one PWM period.
        ic: :func:`integral_vector` of the config.

    Returns:
        (new sum, I-contribution to the duty).
    """
    mag = abs(error)
    if mag <= ic[TOLERANCE] or mag > ic[OUTER_LIMIT]:
        return 0.0, 0.0  # at the reference or far from it: no integral (Figure 6.2)
    if (total > 0.0 and error < 0.0) or (total < 0.0 and error > 0.0):
        total = 0.0  # the error changed sign: start again
    direction = 1 if error > 0.0 else -1
    if saturated_sign != direction:  # anti-windup: no growth into saturation
        total += error * sample_time_s  # the sum of (6.4)
    gain = ic[GAIN_SUPPLY] if total > 0.0 else ic[GAIN_EXHAUST]  # K/T_i per valve (6.3.4)
    return total, gain * total
