"""P + feedforward with a position-dependent P-part (gain scheduling, thesis 6.3.5 and 7.2).

    K_v(y) = K_v · (1 + a_v·(y − 0.5)),   clipped at 0,

on top of :mod:`baselines.p_feedforward`; a_v = 0 gives the thesis's controller. The
thesis (6.3.5) observes that the supply valve needs a smaller gain at small positions
(overshoot) and a larger one at large positions (too slow): a_sup > 0.
"""

from __future__ import annotations

from dataclasses import dataclass

from baselines.base import check_field
from baselines.p_feedforward import PFeedforwardConfig, PFeedforwardController


@dataclass(frozen=True, slots=True)
class GainScheduledConfig(PFeedforwardConfig):
    """:class:`PFeedforwardConfig` plus the slopes of the gain schedule."""

    gain_slope_supply: float = 0.0
    """a_sup: relative change of K_sup per fraction of stroke [-]."""
    gain_slope_exhaust: float = 0.0
    """a_exh: relative change of K_exh per fraction of stroke [-]."""

    def __post_init__(self) -> None:
        PFeedforwardConfig.__post_init__(self)
        check_field("GainScheduledConfig", "gain_slope_supply", self.gain_slope_supply, -10, 10)
        check_field("GainScheduledConfig", "gain_slope_exhaust", self.gain_slope_exhaust, -10, 10)


class GainScheduledController(PFeedforwardController):
    """P + feedforward from position with K(y)."""

    name = "gain_scheduled"
    scheduled = True

    def __init__(self, config: GainScheduledConfig | None = None) -> None:
        super().__init__(config or GainScheduledConfig())
