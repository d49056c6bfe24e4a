"""P + feedforward from position *and* coil resistance (thesis 5.2, Figure 5.4; 7.2).

A hot coil has a larger resistance (5.1), a smaller steady current and a shorter time
constant, so it needs a larger duty to open. The feedforward of
:mod:`baselines.gain_scheduled` is corrected by the measured resistance ratio
ρ_v = R_v/R_0 (observation entries 4 and 5, env option ``include_coil_resistance=True``):

    f_v(y, ρ_v) = s·f_v(y) + g_v·(ρ_v − 1)

g_v is identified by :func:`baselines.identification.identify_resistance_sensitivity`.
The observation must carry the resistance entries (build the env with
``include_coil_resistance=True``, and no history/privileged entries before them: they come
right after the previous action); :attr:`env_kwargs` says so to the evaluation runner.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from baselines.base import check_field
from baselines.gain_scheduled import GainScheduledConfig, GainScheduledController


@dataclass(frozen=True, slots=True)
class ResistanceFeedforwardConfig(GainScheduledConfig):
    """:class:`GainScheduledConfig` plus the resistance slopes g_v."""

    resistance_slope_supply: float = 0.197
    """g_sup [duty per unit of R/R_0], identified on the nominal plant at 100 °C."""
    resistance_slope_exhaust: float = 0.251
    """g_exh [duty per unit of R/R_0]."""

    def __post_init__(self) -> None:
        GainScheduledConfig.__post_init__(self)
        o = "ResistanceFeedforwardConfig"
        check_field(o, "resistance_slope_supply", self.resistance_slope_supply, -5.0, 5.0)
        check_field(o, "resistance_slope_exhaust", self.resistance_slope_exhaust, -5.0, 5.0)


class ResistanceFeedforwardController(GainScheduledController):
    """Feedforward from position and coil resistance, position-dependent P."""

    name = "resistance_feedforward"
    env_kwargs = {"include_coil_resistance": True}

    def __init__(self, config: ResistanceFeedforwardConfig | None = None) -> None:
        super().__init__(config or ResistanceFeedforwardConfig())

    def _resistance_index(self, obs: np.ndarray) -> int:
        r = self.layout.coil_resistance
        if r.stop - r.start != 2 or obs.shape[1] < self.layout.size:
            raise ValueError(
                f"{self.name} needs the coil-resistance observation (got an observation of size "
                f"{obs.shape[1]}); build the env with include_coil_resistance=True"
            )
        return r.start
