"""Model-based lookahead "oracle": a reference for what a controller could reach.

It is *not* a realisable controller: it reads the true plant state and parameters. Every
PWM period it copies the state vector and, for each candidate duty of a grid, simulates
with the numba plant (:func:`pneumo_env.physics.integrator.step_period`) ``hold_periods``
periods at that duty and then coasts with both valves shut to a horizon of ``horizon``
periods, scoring

    J(u) = Σ_k |r − x_k| / stroke  +  w_open · openings(u)

with the reference held at its present value (the oracle does not see the future). The
duty with the smallest J is applied (ties: the smaller |u|).

State source: ``info["state"]`` of the env (the documented full state, SI units, in
:data:`pneumo_env.physics.layout.STATE_NAMES` order) and the episode's plant parameters
``env.unwrapped.params``, handed over by the evaluation runner through :meth:`observe`
after ``reset`` and after every ``step``. Cost: ``len(candidates)·horizon`` plant periods
per PWM period (default 21·8 = 168, ≈ 2-5 ms on this machine).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numba import njit

from baselines.base import ClassicController, check_field
from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import N_TRACE_COLS, step_period


@njit(cache=True)
def lookahead_costs(y0, p, reference_m, candidates, hold, horizon, opening_weight, out):
    """J of each signed candidate duty from state ``y0`` (not modified); result in ``out``."""
    counts = np.zeros(2, dtype=np.int64)
    trace = np.empty((0, N_TRACE_COLS))
    ntrace = np.zeros(1, dtype=np.int64)
    stroke = p[L.PC_X_CYL_MAX]
    for c in range(candidates.shape[0]):
        y = y0.copy()
        u = candidates[c]
        counts[:] = 0
        cost = 0.0
        for k in range(horizon):
            ds, de = 0.0, 0.0
            if k < hold:
                ds, de = max(u, 0.0), max(-u, 0.0)
            if step_period(y, p, ds, de, counts, trace, ntrace) < 0:
                cost = 1e300
                break
            cost += abs(reference_m - y[L.X_CYL]) / stroke
        out[c] = cost + opening_weight * (counts[0] + counts[1])


@dataclass(frozen=True, slots=True)
class OracleConfig:
    """Candidate grid, horizon and cost weight."""

    candidates: tuple[float, ...] = tuple(np.round(np.linspace(-1.0, 1.0, 41), 3).tolist())
    """Signed duties tried every period [-]; must contain 0."""
    horizon: int = 8
    """Periods simulated per candidate [-]."""
    hold_periods: int = 1
    """Periods the candidate is held before coasting [-]."""
    opening_weight: float = 0.02
    """w_open: cost of one opening in (fraction of stroke × period) [-]."""

    def __post_init__(self) -> None:
        o = "OracleConfig"
        if not self.candidates or 0.0 not in self.candidates:
            raise ValueError(f"{o}.candidates={self.candidates!r} must be non-empty and hold 0")
        for u in self.candidates:
            check_field(o, "candidates[i]", u, -1.0, 1.0)
        check_field(o, "horizon", self.horizon, 1, 1000)
        check_field(o, "hold_periods", self.hold_periods, 1, self.horizon)
        check_field(o, "opening_weight", self.opening_weight, 0.0, 1e6)


class OracleController(ClassicController):
    """Lookahead on the true plant (privileged). Single environment only."""

    name = "oracle"

    def __init__(self, config: OracleConfig | None = None, params: PlantParams | None = None):
        super().__init__(config or OracleConfig())
        c = self.config
        order = np.argsort(np.abs(np.array(c.candidates)), kind="stable")
        self._candidates = np.array(c.candidates, dtype=np.float64)[order]
        self._costs = np.empty(len(self._candidates))
        self._p = (params or PlantParams()).to_array()
        self._state: np.ndarray | None = None

    def observe(self, env: Any, info: dict[str, Any]) -> None:
        """Take the true state from ``info["state"]`` and the episode's parameters from env."""
        self._state = np.array([info["state"][name] for name in L.STATE_NAMES], dtype=np.float64)
        params = getattr(getattr(env, "unwrapped", env), "params", None)
        if isinstance(params, PlantParams):
            self._p = params.to_array()

    def _act(self, obs: np.ndarray, memory: Any) -> float:
        if len(self._memory) != 1:
            raise ValueError("the oracle controls a single environment")
        if self._state is None:
            raise RuntimeError("call observe(env, info) after reset and each step")
        c = self.config
        ref_m = float(obs[self.layout.reference]) * self._p[L.PC_X_CYL_MAX]
        lookahead_costs(
            self._state, self._p, ref_m, self._candidates, c.hold_periods, c.horizon,
            c.opening_weight, self._costs,
        )  # fmt: skip
        return float(self._candidates[int(np.argmin(self._costs))])
