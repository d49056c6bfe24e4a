"""Discrete PID of thesis 6.3 with separate supply/exhaust gains and the special I-part.

    u_n = K_v·e_n + I_n + K_v·T_d,v·(e_n − e_{n−1})/T_S            (6.4)

with ``v`` = supply while e_n > 0 and exhaust while e_n < 0 (6.3.4), ``I_n`` the I-part of
:mod:`baselines.integral` (6.3.3; K/T_i = ``integral.gain_*``) and the D-part on the error.
An optional dead band zeroes the output for |e| below ``deadband`` (the reference is reached:
the valves must stay shut, 6.3.3).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numba import njit

from baselines.base import ClassicController, check_field, clip_duty, reset_rows
from baselines.integral import IntegralConfig, integral_update, integral_vector, saturation_sign


@dataclass(frozen=True, slots=True)
class PIDConfig:
    """Gains of (6.4); errors in fractions of stroke, duty in [−1, 1]."""

    gain_supply: float = 3.0
    """K while e > 0 [duty per fraction of stroke]. Thesis 6.3.4 example: K = 3."""
    gain_exhaust: float = 3.0
    """K while e < 0."""
    derivative_time_supply_s: float = 0.0
    """T_d while e > 0 [s]."""
    derivative_time_exhaust_s: float = 0.0
    """T_d while e < 0 [s]."""
    deadband: float = 0.0
    """|e| at or below which u = 0 [fraction of stroke]."""
    integral: IntegralConfig = field(default_factory=IntegralConfig)
    """The I-part (6.3.3); ``gain_*`` = 0 gives a PD controller."""

    def __post_init__(self) -> None:
        o = "PIDConfig"
        check_field(o, "gain_supply", self.gain_supply, 0.0, 1e3)
        check_field(o, "gain_exhaust", self.gain_exhaust, 0.0, 1e3)
        check_field(o, "derivative_time_supply_s", self.derivative_time_supply_s, 0.0, 10.0)
        check_field(o, "derivative_time_exhaust_s", self.derivative_time_exhaust_s, 0.0, 10.0)
        check_field(o, "deadband", self.deadband, 0.0, 1.0)
        if not isinstance(self.integral, IntegralConfig):
            raise ValueError(f"PIDConfig.integral={self.integral!r} must be an IntegralConfig")


PREVIOUS_ERROR, HAS_PREVIOUS, INTEGRAL, PREVIOUS_U = range(4)
"""Columns of the PID's per-row state."""


@njit(cache=True, error_model="numpy")
def pid_batch(obs, error_index, sample_time_s, gains, ic, state, starts, initial, out):
    """(6.4) for every row of ``obs``; ``state`` (n, 4) updated, clipped duties in ``out``.

    ``gains``: K_sup, K_exh, T_d,sup, T_d,exh, dead band; ``ic``: the I-part's vector.
    """
    k_sup, k_exh, td_sup, td_exh, deadband = gains[0], gains[1], gains[2], gains[3], gains[4]
    t_s = sample_time_s
    reset_rows(state, starts, initial)
    for r in range(obs.shape[0]):
        s = state[r]
        e = np.float64(obs[r, error_index])  # e_n = r_n − y_n
        de = e - s[PREVIOUS_ERROR] if s[HAS_PREVIOUS] != 0.0 else 0.0  # e_n − e_{n−1}
        s[PREVIOUS_ERROR] = e
        s[HAS_PREVIOUS] = 1.0
        total, i_part = integral_update(s[INTEGRAL], e, saturation_sign(s[PREVIOUS_U]), t_s, ic)
        s[INTEGRAL] = total  # I_n of (6.4), 6.3.3
        if abs(e) <= deadband:
            u = 0.0
        elif e > 0.0:  # supply valve (6.1): K_sup·(e + T_d·Δe/T_S) + I
            u = k_sup * (e + td_sup * de / t_s) + i_part
            if u < 0.0:
                u = 0.0  # the D-part may close the supply valve, not open the exhaust
        else:  # exhaust valve (6.2)
            u = k_exh * (e + td_exh * de / t_s) + i_part
            if u > 0.0:
                u = 0.0
        s[PREVIOUS_U] = u
        out[r, 0] = clip_duty(u)


class PIDController(ClassicController):
    """Thesis PID (6.3) as an SB3-style policy."""

    name = "pid"
    state_columns = ("previous_error", "has_previous", "integral", "previous_u")

    def __init__(self, config: PIDConfig | None = None) -> None:
        super().__init__(config or PIDConfig())
        c = self.config
        self._gains = np.array(
            [
                c.gain_supply,
                c.gain_exhaust,
                c.derivative_time_supply_s,
                c.derivative_time_exhaust_s,
                c.deadband,
            ],
            dtype=np.float64,
        )
        self._ic = integral_vector(c.integral)

    def _act_batch(
        self, obs: np.ndarray, state: np.ndarray, starts: np.ndarray, out: np.ndarray
    ) -> None:
        pid_batch(
            obs, self.layout.error, self.sample_time_s, self._gains, self._ic, state, starts,
            self._initial, out,
        )  # fmt: skip
