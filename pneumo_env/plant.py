"""Python face of the numba plant: one object, one PWM period per call."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pneumo_env.params import PlantParams, check_range
from pneumo_env.physics import layout as L
from pneumo_env.physics.run import PlantError, PlantRunner
from pneumo_env.physics.state import rest_state as physics_rest_state
from pneumo_env.physics.state import spring_balance_pressure

__all__ = [
    "TRACE_COLUMNS",
    "PeriodResult",
    "Plant",
    "PlantError",
    "check_duty",
    "rest_state",
    "simulate",
]

TRACE_COLUMNS = ("t_s", *L.STATE_NAMES, "supply_coil_voltage_v", "exhaust_coil_voltage_v")


@dataclass(frozen=True)
class PeriodResult:
    """Outcome of one PWM period."""

    openings: np.ndarray
    """int64[2]: openings of the supply and the exhaust valve in this period."""
    substeps: int
    """Substeps the integrator took (a cost measure)."""
    trace: np.ndarray | None
    """(n, len(TRACE_COLUMNS)) substep trace, time relative to the period start; or None."""


def rest_state(
    params: PlantParams, position_m: float = 0.0, pressure_pa: float | None = None
) -> np.ndarray:
    """A state at rest: coils dead, plungers seated, piston held at ``position_m``.

    Without ``pressure_pa`` the pressure is the one that balances the spring at
    that position, P = P_atm + (k·x + F_cylpld)/A (from (2.23) with zero friction);
    at x = 0 that is the ≈ 2 bar of thesis 5.5.
    """
    check_range("rest_state", "position_m", position_m, 0.0, params.cylinder.stroke_m)
    p = params.to_array()
    if pressure_pa is None:
        pressure_pa = spring_balance_pressure(p, position_m)
    check_range(
        "rest_state", "pressure_pa", pressure_pa, 0.0, max(params.supply_pressure_pa, 1.0), True
    )
    return physics_rest_state(p, position_m, pressure_pa)


def check_duty(name: str, duty: float) -> float:
    """A duty in [0, 1] as float; anything else (NaN included) raises ValueError."""
    if isinstance(duty, bool):
        raise ValueError(f"{name}={duty!r} is a bool, not a duty; allowed range [0, 1]")
    try:
        d = float(duty)
    except (TypeError, ValueError):
        raise ValueError(f"{name}={duty!r} is not a number; allowed range [0, 1]") from None
    if not (0.0 <= d <= 1.0):  # also catches NaN
        raise ValueError(f"{name}={duty!r} is outside the allowed range [0, 1]")
    return d


class Plant:
    """The actuator plant: a state vector advanced one PWM period at a time.

    Args:
        params: plant parameters (default: the nominal set).
        position_m: initial piston position, at rest (see :func:`rest_state`).
    """

    def __init__(self, params: PlantParams | None = None, position_m: float = 0.0) -> None:
        self.params = params if params is not None else PlantParams()
        self.p = self.params.to_array()
        self.state = rest_state(self.params, position_m)
        self.time_s = 0.0
        self._runner = PlantRunner(self.p)

    def reset(self, state: np.ndarray | None = None, position_m: float = 0.0) -> np.ndarray:
        self.state = (
            rest_state(self.params, position_m) if state is None else np.array(state, float)
        )
        self.time_s = 0.0
        return self.state

    def step(
        self,
        duty_supply: float,
        duty_exhaust: float,
        trace: bool = False,
        max_trace_rows: int = 20_000,
    ) -> PeriodResult:
        """Advance one PWM period with the given duties (each in [0, 1]).

        Raises:
            ValueError: a duty outside [0, 1].
            PlantError: the integrator failed (see :mod:`pneumo_env.physics.run`).
        """
        ds = check_duty("duty_supply", duty_supply)
        de = check_duty("duty_exhaust", duty_exhaust)
        run = self._runner
        n = run.step(self.state, ds, de, self.time_s, max_trace_rows if trace else 0)
        self.time_s += run.period_s
        return PeriodResult(run.openings.copy(), n, run.trace() if trace else None)

    @property
    def piston_position_m(self) -> float:
        return float(self.state[L.X_CYL])

    @property
    def pressure_pa(self) -> float:
        return float(self.state[L.P_CYL])


def simulate(
    params: PlantParams, duties: np.ndarray, state: np.ndarray | None = None, trace: bool = False
) -> dict[str, np.ndarray]:
    """Run a (n, 2) sequence of (supply, exhaust) duties; per-period end states and openings.

    Returns ``states`` ((n + 1, N_STATE), the initial state first), ``openings``
    ((n, 2)), ``t`` (the period boundaries [s]) and, with ``trace``, ``trace`` (every
    substep, time from the start of the run).

    Raises:
        ValueError: ``duties`` is not (n, 2) or holds a duty outside [0, 1].
        PlantError: the integrator failed.
    """
    duties = np.asarray(duties, dtype=float)
    if duties.ndim != 2 or duties.shape[1] != 2:
        raise ValueError(f"duties must have shape (n, 2), got {duties.shape}")
    bad = ~((duties >= 0.0) & (duties <= 1.0))
    if bad.any():
        k, j = np.argwhere(bad)[0]
        check_duty(f"duties[{k}, {j}]", duties[k, j])
    run = PlantRunner(params.to_array())
    y = rest_state(params) if state is None else np.array(state, float)
    t = np.arange(len(duties) + 1) * run.period_s
    y0 = y.copy()
    if not trace:
        states, openings, _ = run.run(y, duties)
        return {"states": np.vstack([y0, states]), "openings": openings, "t": t}
    states = np.empty((len(duties) + 1, L.N_STATE))
    openings = np.zeros((len(duties), L.N_VALVES), dtype=np.int64)
    states[0] = y0
    traces = []
    for k, (ds, de) in enumerate(duties):
        run.step(y, ds, de, t[k], trace_rows=20_000)
        states[k + 1] = y
        openings[k] = run.openings
        tr = run.trace()
        tr[:, L.TRACE_TIME] += t[k]
        traces.append(tr)
    tr_all = np.concatenate(traces) if traces else np.empty((0, L.N_TRACE_COLS))
    return {"states": states, "openings": openings, "t": t, "trace": tr_all}
