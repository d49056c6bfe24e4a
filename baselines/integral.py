"""The thesis's I-part (6.3.3), shared by the PID and the fuzzy-I controller.

The sum of (6.4) is only updated while the error is outside the tolerance and inside an
outer limit (a steady-state error the proportional part cannot open a valve for, Figure
6.2); anywhere else it is reset to zero, because the plant is integrating (5.4) and a held
integral would keep a valve pulsing at zero error. Anti-windup: while the commanded duty is
saturated in the direction of the error, the sum is not increased (conditional integration).
"""

from __future__ import annotations

from dataclasses import dataclass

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


class IntegralPart:
    """State of one environment's I-part: the sum Σ e_k·T_S of (6.4)."""

    __slots__ = ("config", "total")

    def __init__(self, config: IntegralConfig) -> None:
        self.config = config
        self.total = 0.0

    def update(self, error: float, saturated_sign: int, sample_time_s: float) -> float:
        """Update the sum with ``error`` and return the I-contribution to the duty.

        Args:
            error: e_n [fraction of stroke].
            saturated_sign: sign of the duty if the previous command was saturated, else 0.
            sample_time_s: T_S of (6.4) [s], one PWM period.
        """
        c = self.config
        mag = abs(error)
        if mag <= c.tolerance or mag > c.outer_limit:
            self.total = 0.0
            return 0.0
        if (self.total > 0.0 and error < 0.0) or (self.total < 0.0 and error > 0.0):
            self.total = 0.0  # the error changed sign: start again
        direction = 1 if error > 0.0 else -1
        if saturated_sign != direction:  # anti-windup: no growth into saturation
            self.total += error * sample_time_s
        gain = c.gain_supply if self.total > 0.0 else c.gain_exhaust
        return gain * self.total
