"""The observation layout: one object names every entry of the env's observation vector.

:class:`ObservationLayout` is built from the env's observation options. The env's bounds
(:meth:`ObservationLayout.bounds`), the engine that writes the observation, the classic
controllers that read it and the residual wrapper that extends it all use it; nobody else
counts indices.

=========================  ======================  ==========================================
slice                      size                    entry
=========================  ======================  ==========================================
``position``               1                       measured piston position [stroke]
``reference``              1                       reference [stroke]
``error``                  1                       reference − measured position [stroke]
``previous_action``        action_dim              the previous (clipped) action
``coil_resistance``        2 (option)              supply, exhaust coil resistance / R_0
``position_history``       history                 measured positions of steps t−1 … t−h
``action_history``         history · action_dim    actions of steps t−2 … t−h−1
``privileged``             7 (option)              true plant states (see below)
``reference_history``      reference_history       references of steps t−1 … t−h_r (option)
``supply_pressure``        1 (option)              supply gauge pressure / nominal gauge pressure
``identification``         5 (option)              long-window plant identification (below)
=========================  ======================  ==========================================

Privileged entries (for an asymmetric critic): (P − P_atm)/(P_sup − P_atm), true position
[stroke], piston velocity [stroke/period], supply and exhaust lift [plunger stroke], supply
and exhaust current [V/R_0].

Identification entries (option ``identification_window`` W > 0; :func:`pneumo_env.envs.
kernels.update_identification`, exponential forgetting λ = 1 − 1/W, so ~W steps): the
least-squares gains of the measured position change per unit duty of the supply valve and
of the exhaust valve [stroke per period per unit duty], the share of steps each valve was
driven [-] and the mean measured error reference − position [stroke]. All start at 0.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L

POSITION_BOUNDS = (-0.25, 1.25)
"""Measured position [stroke]: a noisy sensor may read a little outside the stroke."""
REFERENCE_BOUNDS = (0.0, 1.0)
ERROR_BOUNDS = (-1.25, 1.25)
RESISTANCE_BOUNDS = (0.0, 3.0)
"""Coil resistance / nominal R_0 [-]: (5.1) from −273 °C to ~470 °C, with spread."""
SUPPLY_PRESSURE_BOUNDS = (0.0, 2.0)
"""(P_sup − P_atm) / (P_sup,0 − P_atm) [-]: 0 to twice the nominal 7.2 bar gauge."""
IDENTIFICATION_NAMES = (
    "supply_gain",
    "exhaust_gain",
    "supply_share",
    "exhaust_share",
    "mean_error",
)
IDENTIFICATION_LOW = (-2.0, -2.0, 0.0, 0.0, -1.25)
IDENTIFICATION_HIGH = (2.0, 2.0, 1.0, 1.0, 1.25)
"""Gains [stroke per period per unit duty]: at full duty the v1 plant moves at most 0.22 of
the stroke per period (0.24 on ``harsh``; measured from x = 0, 5 seeds each, filling then
venting), so ±2 clips only the first steps' noisy quotients."""
PRIVILEGED_NAMES = (
    "pressure",
    "true_position",
    "piston_velocity",
    "supply_lift",
    "exhaust_lift",
    "supply_current",
    "exhaust_current",
)
PRIVILEGED_LOW = (-0.5, -0.1, -1.0, -0.5, -0.5, -1.0, -1.0)
PRIVILEGED_HIGH = (1.5, 1.1, 1.0, 1.5, 1.5, 2.0, 2.0)


@dataclass(frozen=True, slots=True)
class ObservationLayout:
    """Named slices of the observation vector for one set of observation options.

    Args:
        action_dim: 1 (signed action) or 2 (two-channel).
        include_coil_resistance: the coil-resistance pair is observed.
        history: number of past measured positions (and actions) observed.
        privileged: the 7 true plant states are observed.
        reference_history: number of past references observed (the ECU knows the set-points
            it was given; on a moving reference they tell its rate, which the present
            reference and the position history do not).
        supply_pressure: the supply pressure is observed (a tank-pressure reading; not an
            input of the thesis's ECU).
        identification: the 5 identification-filter entries are observed (the filter's
            window is an env option; the layout only needs to know they are there).
    """

    action_dim: int = 1
    include_coil_resistance: bool = False
    history: int = 0
    privileged: bool = False
    reference_history: int = 0
    supply_pressure: bool = False
    identification: bool = False

    def __post_init__(self) -> None:
        if self.action_dim not in (1, 2):
            raise ValueError(f"ObservationLayout.action_dim={self.action_dim!r} must be 1 or 2")

    @classmethod
    def from_env_kwargs(cls, kwargs: dict[str, Any]) -> ObservationLayout:
        """The layout an env built with these keyword arguments has (defaults elsewhere)."""
        return cls(
            action_dim=2 if kwargs.get("action_mode", "signed") == "two_channel" else 1,
            include_coil_resistance=bool(kwargs.get("include_coil_resistance", False)),
            history=int(kwargs.get("history", 0)),
            privileged=bool(kwargs.get("privileged", False)),
            reference_history=int(kwargs.get("reference_history", 0)),
            supply_pressure=bool(kwargs.get("include_supply_pressure", False)),
            identification=int(kwargs.get("identification_window", 0)) > 0,
        )

    # ------------------------------------------------------------------ slices
    @property
    def position(self) -> int:
        return 0

    @property
    def reference(self) -> int:
        return 1

    @property
    def error(self) -> int:
        return 2

    @property
    def previous_action(self) -> slice:
        return slice(3, 3 + self.action_dim)

    @property
    def coil_resistance(self) -> slice:
        start = self.previous_action.stop
        return slice(start, start + (2 if self.include_coil_resistance else 0))

    @property
    def position_history(self) -> slice:
        start = self.coil_resistance.stop
        return slice(start, start + self.history)

    @property
    def action_history(self) -> slice:
        start = self.position_history.stop
        return slice(start, start + self.history * self.action_dim)

    @property
    def privileged_states(self) -> slice:
        start = self.action_history.stop
        return slice(start, start + (len(PRIVILEGED_NAMES) if self.privileged else 0))

    @property
    def reference_history_slice(self) -> slice:
        start = self.privileged_states.stop
        return slice(start, start + self.reference_history)

    @property
    def supply_pressure_slice(self) -> slice:
        start = self.reference_history_slice.stop
        return slice(start, start + (1 if self.supply_pressure else 0))

    @property
    def identification_slice(self) -> slice:
        start = self.supply_pressure_slice.stop
        return slice(start, start + (len(IDENTIFICATION_NAMES) if self.identification else 0))

    @property
    def size(self) -> int:
        return self.identification_slice.stop

    # ------------------------------------------------------------------ bounds
    def bounds(self, action_low: Any, action_high: Any) -> tuple[np.ndarray, np.ndarray]:
        """Low and high float32 bounds, entry by entry."""
        low = np.empty(self.size, np.float64)
        high = np.empty(self.size, np.float64)
        low[self.position], high[self.position] = POSITION_BOUNDS
        low[self.reference], high[self.reference] = REFERENCE_BOUNDS
        low[self.error], high[self.error] = ERROR_BOUNDS
        low[self.previous_action], high[self.previous_action] = action_low, action_high
        low[self.coil_resistance], high[self.coil_resistance] = RESISTANCE_BOUNDS
        low[self.position_history], high[self.position_history] = POSITION_BOUNDS
        low[self.action_history] = np.tile(action_low, self.history)
        high[self.action_history] = np.tile(action_high, self.history)
        low[self.privileged_states] = PRIVILEGED_LOW if self.privileged else ()
        high[self.privileged_states] = PRIVILEGED_HIGH if self.privileged else ()
        low[self.reference_history_slice], high[self.reference_history_slice] = REFERENCE_BOUNDS
        low[self.supply_pressure_slice], high[self.supply_pressure_slice] = SUPPLY_PRESSURE_BOUNDS
        low[self.identification_slice] = IDENTIFICATION_LOW if self.identification else ()
        high[self.identification_slice] = IDENTIFICATION_HIGH if self.identification else ()
        return low.astype(np.float32), high.astype(np.float32)

    def offsets(self) -> np.ndarray:
        """The slice starts as an int64 vector for the numba engine kernel (see ``kernels``)."""
        return np.array(
            [
                self.action_dim,
                self.coil_resistance.start,
                1 if self.include_coil_resistance else 0,
                self.position_history.start,
                self.history,
                self.action_history.start,
                self.privileged_states.start,
                1 if self.privileged else 0,
                self.reference_history_slice.start,
                self.reference_history,
                self.size,
                self.supply_pressure_slice.start,
                1 if self.supply_pressure else 0,
                self.identification_slice.start,
                1 if self.identification else 0,
            ],
            dtype=np.int64,
        )


def privileged_constants(b: PlantParams) -> np.ndarray:
    """Normalisers of the privileged entries, from the base (not the randomised) parameters.

    (P_atm, P_sup − P_atm, stroke, period, supply and exhaust plunger stroke, V/R_0 of each).
    """
    return np.array(
        [
            b.atmospheric_pressure_pa,
            b.supply_pressure_pa - b.atmospheric_pressure_pa,
            b.cylinder.stroke_m,
            b.period_s,
            b.supply.stroke_m,
            b.exhaust.stroke_m,
            b.pwm_voltage_v / b.supply.coil_resistance_ohm,
            b.pwm_voltage_v / b.exhaust.coil_resistance_ohm,
        ]
    )


# The state slots the privileged entries read, in PRIVILEGED_NAMES order.
PRIVILEGED_STATES = (L.P_CYL, L.X_CYL, L.V_CYL, L.X_SUP, L.X_EXH, L.I_SUP, L.I_EXH)
