"""Discrete PID of thesis 6.3 with separate supply/exhaust gains and the special I-part.

    u_n = K_v·e_n + I_n + K_v·T_d,v·(e_n − e_{n−1})/T_S            (6.4)

with ``v`` = supply while e_n > 0 and exhaust while e_n < 0 (6.3.4), ``I_n`` the I-part of
:mod:`baselines.integral` (6.3.3; K/T_i = ``integral.gain_*``) and the D-part on the error.
An optional dead band zeroes the output for |e| below ``deadband`` (the reference is reached:
the valves must stay shut, 6.3.3).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from baselines.base import ClassicController, check_field
from baselines.integral import IntegralConfig, IntegralPart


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


class _Memory:
    __slots__ = ("integral", "previous_error", "previous_u")

    def __init__(self, config: IntegralConfig) -> None:
        self.integral = IntegralPart(config)
        self.previous_error: float | None = None
        self.previous_u = 0.0


def saturation_sign(u: float) -> int:
    """+1/−1 if the duty ``u`` was saturated at +1/−1, else 0 (anti-windup)."""
    return 1 if u >= 1.0 else (-1 if u <= -1.0 else 0)


class PIDController(ClassicController):
    """Thesis PID (6.3) as an SB3-style policy."""

    name = "pid"

    def __init__(self, config: PIDConfig | None = None) -> None:
        super().__init__(config or PIDConfig())

    def _new_memory(self) -> Any:
        return _Memory(self.config.integral)

    def _act(self, obs: np.ndarray, memory: Any) -> float:
        c = self.config
        e = float(obs[self.layout.error])
        de = 0.0 if memory.previous_error is None else e - memory.previous_error
        memory.previous_error = e
        t_s = self.sample_time_s
        i_part = memory.integral.update(e, saturation_sign(memory.previous_u), t_s)
        if abs(e) <= c.deadband:
            u = 0.0
        elif e > 0.0:
            u = c.gain_supply * (e + c.derivative_time_supply_s * de / t_s) + i_part
            u = max(u, 0.0)  # the D-part may close the supply valve, not open the exhaust
        else:
            u = c.gain_exhaust * (e + c.derivative_time_exhaust_s * de / t_s) + i_part
            u = min(u, 0.0)
        memory.previous_u = u
        return u
