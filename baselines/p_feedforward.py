"""P controller with feedforward from position (thesis 6.6, Figure 6.16).

Outside a dead band, the valve chosen by the sign of the error (6.1)-(6.2) gets the duty at
the verge of moving the piston at the measured position, f_v(y) (6.6.1, identified by
:mod:`baselines.identification`), plus a P-part on the error:

    u =  s·f_sup(y) + K_sup·e        for e >  δ
    u = −s·f_exh(y) + K_exh·e        for e < −δ
    u =  0                           for |e| <= δ

``s`` (``feedforward_scale``) trims the identified curve: s slightly below 1 keeps a
small error from opening the valve, s = 1 puts the plunger exactly at the verge.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from baselines.base import ClassicController, check_field
from baselines.identification import evaluate_curve

NOMINAL_SUPPLY_FEEDFORWARD = (0.1940, 0.0802, -0.0035)
"""f_sup(y) = c0 + c1·y + c2·y², identified on the nominal plant
(``baselines/configs/feedforward_nominal.yaml``)."""
NOMINAL_EXHAUST_FEEDFORWARD = (0.2857, -0.0552, -0.0028)
"""f_exh(y), same procedure."""


def check_coefficients(owner: str, name: str, value: Any) -> None:
    if not (
        isinstance(value, tuple)
        and 1 <= len(value) <= 8
        and all(isinstance(c, (int, float)) and np.isfinite(c) for c in value)
    ):
        raise ValueError(f"{owner}.{name}={value!r} must be a tuple of 1-8 finite numbers")


@dataclass(frozen=True, slots=True)
class PFeedforwardConfig:
    """Feedforward curves, P gains and dead band."""

    supply_feedforward: tuple[float, ...] = NOMINAL_SUPPLY_FEEDFORWARD
    """Polynomial coefficients (c0, c1, …) of f_sup(y) [duty]."""
    exhaust_feedforward: tuple[float, ...] = NOMINAL_EXHAUST_FEEDFORWARD
    """Polynomial coefficients of f_exh(y) [duty]."""
    feedforward_scale: float = 1.0
    """s: factor on both feedforward curves [-]."""
    gain_supply: float = 3.0
    """K_sup [duty per fraction of stroke]."""
    gain_exhaust: float = 3.0
    """K_exh [duty per fraction of stroke]."""
    deadband: float = 0.005
    """δ [fraction of stroke]."""

    def __post_init__(self) -> None:
        o = type(self).__name__
        check_coefficients(o, "supply_feedforward", self.supply_feedforward)
        check_coefficients(o, "exhaust_feedforward", self.exhaust_feedforward)
        check_field(o, "feedforward_scale", self.feedforward_scale, 0.0, 3.0)
        check_field(o, "gain_supply", self.gain_supply, 0.0, 1e3)
        check_field(o, "gain_exhaust", self.gain_exhaust, 0.0, 1e3)
        check_field(o, "deadband", self.deadband, 0.0, 1.0)


class PFeedforwardController(ClassicController):
    """Thesis 6.6 P + feedforward from position as an SB3-style policy."""

    name = "p_feedforward"

    def __init__(self, config: PFeedforwardConfig | None = None) -> None:
        super().__init__(config or PFeedforwardConfig())

    def _gain(self, supply: bool, y: float) -> float:
        return self.config.gain_supply if supply else self.config.gain_exhaust

    def _feedforward(self, supply: bool, y: float, obs: np.ndarray) -> float:
        c = self.config
        curve = c.supply_feedforward if supply else c.exhaust_feedforward
        return c.feedforward_scale * evaluate_curve(curve, y)

    def _act(self, obs: np.ndarray, memory: Any) -> float:
        e, y = float(obs[self.layout.error]), float(obs[self.layout.position])
        if abs(e) <= self.config.deadband:
            return 0.0
        supply = e > 0.0
        ff = self._feedforward(supply, y, obs)
        u = self._gain(supply, y) * e
        return ff + u if supply else -ff + u
