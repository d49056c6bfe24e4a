"""Python face of the numba plant: one object, one PWM period per call."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pneumo_env.params import PlantParams, check_range
from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import N_TRACE_COLS, step_period
from pneumo_env.physics.state import rest_state as physics_rest_state
from pneumo_env.physics.state import spring_balance_pressure

TRACE_COLUMNS = ("t_s", *L.STATE_NAMES, "supply_coil_voltage_v", "exhaust_coil_voltage_v")


class PlantError(RuntimeError):
    """The integrator failed (non-finite state or a runaway number of substeps)."""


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
        self._counts = np.zeros(2, dtype=np.int64)
        self._ntrace = np.zeros(1, dtype=np.int64)
        self._no_trace = np.empty((0, N_TRACE_COLS))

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
        """Advance one PWM period with the given duties (each in [0, 1])."""
        ds = check_duty("duty_supply", duty_supply)
        de = check_duty("duty_exhaust", duty_exhaust)
        self._counts[:] = 0
        self._ntrace[0] = 0
        buf = np.empty((max_trace_rows, N_TRACE_COLS)) if trace else self._no_trace
        n = step_period(self.state, self.p, ds, de, self._counts, buf, self._ntrace)
        if n < 0:
            raise PlantError(
                f"integrator failed with status {-n} at t={self.time_s:.6f} s "
                f"(duties {ds}, {de}); state={self.state.tolist()}"
            )
        tr = None
        if trace:
            tr = buf[: self._ntrace[0]].copy()
        self.time_s += self.params.period_s
        return PeriodResult(self._counts.copy(), n, tr)

    @property
    def piston_position_m(self) -> float:
        return float(self.state[L.X_CYL])

    @property
    def pressure_pa(self) -> float:
        return float(self.state[L.P_CYL])


def simulate(
    params: PlantParams, duties: np.ndarray, state: np.ndarray | None = None, trace: bool = False
) -> dict[str, np.ndarray]:
    """Run a (n, 2) sequence of (supply, exhaust) duties; per-period end states and openings."""
    duties = np.asarray(duties, dtype=float)
    if duties.ndim != 2 or duties.shape[1] != 2:
        raise ValueError(f"duties must have shape (n, 2), got {duties.shape}")
    plant = Plant(params)
    if state is not None:
        plant.reset(state)
    states = np.empty((len(duties) + 1, L.N_STATE))
    openings = np.zeros((len(duties), 2), dtype=np.int64)
    states[0] = plant.state
    traces = []
    for k, (ds, de) in enumerate(duties):
        r = plant.step(ds, de, trace=trace)
        states[k + 1] = plant.state
        openings[k] = r.openings
        if trace:
            tr = r.trace.copy()
            tr[:, 0] += k * params.period_s
            traces.append(tr)
    out = {
        "states": states,
        "openings": openings,
        "t": np.arange(len(duties) + 1) * params.period_s,
    }
    if trace:
        out["trace"] = np.concatenate(traces) if traces else np.empty((0, N_TRACE_COLS))
    return out
