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
from numba import njit

from baselines.base import ClassicController, check_field, clip_duty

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


(
    SCALE,
    GAIN_SUPPLY,
    GAIN_EXHAUST,
    DEADBAND,
    SLOPE_SUPPLY,
    SLOPE_EXHAUST,
    RESISTANCE_SUPPLY,
    RESISTANCE_EXHAUST,
) = range(8)
"""Positions in the gain vector of :func:`feedforward_batch`."""


@njit(cache=True, error_model="numpy")
def polynomial(coefficients, x):
    """Σ c_k·x^k by Horner's rule, as :func:`baselines.identification.evaluate_curve`."""
    value = 0.0
    for k in range(coefficients.shape[0] - 1, -1, -1):
        value = value * x + coefficients[k]
    return value


@njit(cache=True, error_model="numpy")
def feedforward_batch(obs, error_index, position_index, resistance_index, supply_curve,
                      exhaust_curve, g, scheduled, out):  # fmt: skip
    """P + feedforward (6.6) for every row; clipped duties in ``out``.

    ``g``: the gain vector (SCALE … RESISTANCE_EXHAUST); ``scheduled``: K_v(y) of
    :mod:`baselines.gain_scheduled`; ``resistance_index`` >= 0: the supply coil's
    R/R_0 entry (the exhaust's follows), the correction of
    :mod:`baselines.resistance_feedforward`.
    """
    for r in range(obs.shape[0]):
        e = np.float64(obs[r, error_index])
        y = np.float64(obs[r, position_index])
        if abs(e) <= g[DEADBAND]:
            out[r, 0] = 0.0  # inside the dead band both valves stay shut
            continue
        supply = e > 0.0  # (6.1)-(6.2): the sign of e picks the valve
        ff = g[SCALE] * polynomial(supply_curve if supply else exhaust_curve, y)  # s·f_v(y)
        if resistance_index >= 0:  # + g_v·(ρ_v − 1)
            if supply:
                ff = ff + g[RESISTANCE_SUPPLY] * (np.float64(obs[r, resistance_index]) - 1.0)
            else:
                rho = np.float64(obs[r, resistance_index + 1])
                ff = ff + g[RESISTANCE_EXHAUST] * (rho - 1.0)
        gain = g[GAIN_SUPPLY] if supply else g[GAIN_EXHAUST]
        if scheduled:  # K_v·(1 + a_v·(y − 0.5)), clipped at 0
            k = gain * (1.0 + (g[SLOPE_SUPPLY] if supply else g[SLOPE_EXHAUST]) * (y - 0.5))
            gain = k if k > 0.0 else 0.0
        u = gain * e
        out[r, 0] = clip_duty(ff + u if supply else -ff + u)


class PFeedforwardController(ClassicController):
    """Thesis 6.6 P + feedforward from position as an SB3-style policy."""

    name = "p_feedforward"
    scheduled = False
    """K_v depends on y (:mod:`baselines.gain_scheduled`)."""

    def __init__(self, config: PFeedforwardConfig | None = None) -> None:
        super().__init__(config or PFeedforwardConfig())
        c = self.config
        self._supply_curve = np.array(c.supply_feedforward, dtype=np.float64)
        self._exhaust_curve = np.array(c.exhaust_feedforward, dtype=np.float64)
        g = np.zeros(8)
        g[SCALE], g[GAIN_SUPPLY], g[GAIN_EXHAUST] = (
            c.feedforward_scale,
            c.gain_supply,
            c.gain_exhaust,
        )
        g[DEADBAND] = c.deadband
        g[SLOPE_SUPPLY] = getattr(c, "gain_slope_supply", 0.0)
        g[SLOPE_EXHAUST] = getattr(c, "gain_slope_exhaust", 0.0)
        g[RESISTANCE_SUPPLY] = getattr(c, "resistance_slope_supply", 0.0)
        g[RESISTANCE_EXHAUST] = getattr(c, "resistance_slope_exhaust", 0.0)
        self._g = g

    def _resistance_index(self, obs: np.ndarray) -> int:
        """Where the supply coil's R/R_0 is in ``obs`` (−1: not used)."""
        return -1

    def _act_batch(
        self, obs: np.ndarray, state: np.ndarray, starts: np.ndarray, out: np.ndarray
    ) -> None:
        feedforward_batch(
            obs, self.layout.error, self.layout.position, self._resistance_index(obs),
            self._supply_curve, self._exhaust_curve, self._g, self.scheduled, out,
        )  # fmt: skip
