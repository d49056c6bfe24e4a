"""Reward: tracking accuracy against valve wear.

The valves' life is bounded by their number of openings (thesis 6.1: "the lifespan of the
valves is limited and dependent of the number of closings and openings, it is important to
reach the desired output from a minimum number of openings"). The reward therefore charges
every opening, next to the tracking error and a small price on the duty itself::

    r = -(w_err · |e|   (or w_err · e² with ``squared_error``)
          + w_open · (openings of the supply valve + openings of the exhaust valve)
          + w_duty · |u|)

with ``e = reference − position`` in fractions of the stroke and ``u`` the applied signed
duty (two-channel mode: the sum of both duties).

Default weights. With ``w_err = 1`` a tracking error of 1 % of the stroke costs 0.01 per PWM
period (20 ms). ``w_open = 0.05`` makes one opening cost what that 1 % error costs when it is
held for five periods (0.1 s): an agent should open a valve to remove a 1 % error only when the
error would otherwise last more than about 0.1 s, and a 10 % error is worth removing almost at
any price. ``w_duty = 0.01`` only breaks ties between duties that do not open a valve (a duty
below the opening threshold heats the coil for nothing). The equivalence holds for the absolute
error; with ``squared_error=True`` a 1 % error costs 1e-4 per period and the weights need
retuning (e.g. ``w_err = 100``).
"""

from __future__ import annotations

from dataclasses import dataclass

from pneumo_env.validation import check_bool, check_range

REWARD_TERMS = ("tracking_error", "valve_openings", "duty")
MAX_WEIGHT = 1e6
"""Upper bound of every reward weight. Per PWM period |e| <= about 1 (reference and position
are fractions of the stroke), each valve opens at most about once and the duty magnitude is
at most 2, so with weights <= 1e6 one step costs < 1e7 and a 90,000-step driving-case
episode returns > -1e12: finite in float64 and in the float32 buffers of RL libraries, and so
is the square of that return in a value-function loss (1e24 < 3.4e38). An unbounded weight
(1e308) overflows the sum to -inf. 1e6 is a million times the default error weight, far
above any useful tuning (``squared_error`` needs about 100)."""


@dataclass(frozen=True, slots=True)
class RewardWeights:
    """Weights of the three reward terms, each in [0, :data:`MAX_WEIGHT`] = [0, 1e6]."""

    error_weight: float = 1.0
    """w_err [1/(fraction of stroke)] per period; the price of tracking error."""
    opening_weight: float = 0.05
    """w_open [1/opening]; one opening = 1 % stroke error held for 5 periods."""
    duty_weight: float = 0.01
    """w_duty [1/duty] per period; a small price on coil drive."""
    squared_error: bool = False
    """Charge e² instead of |e|."""

    def __post_init__(self) -> None:
        for name in ("error_weight", "opening_weight", "duty_weight"):
            check_range("RewardWeights", name, getattr(self, name), 0.0, MAX_WEIGHT)
        check_bool("RewardWeights", "squared_error", self.squared_error)


def reward_terms(
    weights: RewardWeights, error: float, openings_total: int, duty_magnitude: float
) -> dict[str, float]:
    """The three (non-negative) costs of one step, keyed by :data:`REWARD_TERMS`.

    Args:
        weights: the reward weights.
        error: reference − true position [fraction of stroke].
        openings_total: openings of both valves in this period.
        duty_magnitude: |u| (signed mode) or the sum of both duties (two-channel mode).

    Returns:
        ``{"tracking_error": ..., "valve_openings": ..., "duty": ...}``; the reward is minus
        their sum.
    """
    e = error * error if weights.squared_error else abs(error)
    return {
        "tracking_error": weights.error_weight * e,
        "valve_openings": weights.opening_weight * openings_total,
        "duty": weights.duty_weight * duty_magnitude,
    }


def total_reward(terms: dict[str, float]) -> float:
    """The reward: minus the sum of the cost terms."""
    return -(terms["tracking_error"] + terms["valve_openings"] + terms["duty"])
