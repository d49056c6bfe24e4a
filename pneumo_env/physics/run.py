"""One way into the kernels for a single plant: work buffers, the call, the status.

Everything above the physics layer that advances one plant goes through
:class:`PlantRunner`: :class:`pneumo_env.plant.Plant`, the bench-log simulation of
:mod:`pneumo_env.calibration.simulation` and the reference solver's comparison
(:func:`pneumo_env.physics.reference_solver.compare_to_reference`). The runner owns
the buffers the kernels write into (opening counts, substep trace), calls
:func:`~pneumo_env.physics.integrator.step_period` (one period) or
:func:`~pneumo_env.physics.sequence.step_periods` (many periods in one numba call),
and turns a failure into one exception, :class:`PlantError`. Plain Python: no numba here.

Status convention
-----------------
This is the one place it is written down. A kernel that advances a plant returns an
int ``n``:

* ``n >= 0``: success; ``n`` is the number of RK4 substeps taken (a cost measure).
* ``n < 0``: failure; ``-n`` is a status code (``integrator.STATUS_*``):
  ``STATUS_NONFINITE`` (1), a state became NaN or ±inf;
  ``STATUS_TOO_MANY_STEPS`` (2), one PWM segment needed more than
  ``integrator.MAX_SUBSTEPS`` substeps (a Zeno loop of events).
  The state vector is then left where the failure found it.

The batch kernel of :mod:`pneumo_env.physics.batch` steps many plants and reports the
worst code over them as a positive number (0: all stepped).
"""

from __future__ import annotations

import numpy as np

from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import (
    MAX_SUBSTEPS,
    STATUS_NONFINITE,
    STATUS_TOO_MANY_STEPS,
    step_period,
)
from pneumo_env.physics.sequence import step_periods

STATUS_TEXT = {
    STATUS_NONFINITE: "non-finite state",
    STATUS_TOO_MANY_STEPS: f"more than {MAX_SUBSTEPS} substeps in one PWM segment",
}


class PlantError(RuntimeError):
    """The integrator failed: a non-finite state or a runaway number of substeps.

    Attributes:
        status: the status code (``integrator.STATUS_*``), or None if not from a kernel.
        time_s: start time of the failed period [s], or None.
        period: index of the failed period, or None.
        duties: (supply, exhaust) duties of the failed period, or None.
    """

    def __init__(
        self,
        message: str,
        *,
        status: int | None = None,
        time_s: float | None = None,
        period: int | None = None,
        duties: tuple[float, float] | None = None,
    ) -> None:
        super().__init__(message)
        self.status = status
        self.time_s = time_s
        self.period = period
        self.duties = duties


def status_text(code: int) -> str:
    """What a status code (positive, ``integrator.STATUS_*``) means."""
    return STATUS_TEXT.get(code, "unknown status")


def plant_error(
    result: int,
    time_s: float,
    period: int,
    duty_sup: float,
    duty_exh: float,
    state: np.ndarray | None = None,
) -> PlantError:
    """The :class:`PlantError` for a kernel's negative ``result`` (see the module docstring)."""
    code = -int(result)
    msg = (
        f"integrator failed with status {code} ({status_text(code)}) in period {period} "
        f"starting at t = {time_s:.6f} s, duties (supply {duty_sup!r}, exhaust {duty_exh!r})"
    )
    if state is not None:
        msg += f"; state = {np.asarray(state).tolist()}"
    return PlantError(
        msg, status=code, time_s=time_s, period=period, duties=(float(duty_sup), float(duty_exh))
    )


class PlantRunner:
    """The kernels' work buffers for one plant, and the calls into them.

    Args:
        p: parameter vector (layout.N_PARAMS), e.g. ``PlantParams().to_array()``; the
            PWM period is read from it (``p[layout.PC_PERIOD]``).

    Attributes:
        p: the parameter vector (float64, contiguous).
        period_s: PWM period T [s] of ``p``.
        openings: int64[2], openings of each valve in the last period :meth:`step` advanced.
    """

    __slots__ = ("p", "period_s", "openings", "_ntrace", "_no_trace", "_trace")

    def __init__(self, p: np.ndarray) -> None:
        p = np.ascontiguousarray(p, dtype=np.float64)
        if p.shape != (L.N_PARAMS,):
            raise ValueError(f"p must have shape ({L.N_PARAMS},), got {p.shape}")
        self.p = p
        self.period_s = float(p[L.PC_PERIOD])
        self.openings = np.zeros(L.N_VALVES, dtype=np.int64)
        self._ntrace = np.zeros(1, dtype=np.int64)
        self._no_trace = np.empty((0, L.N_TRACE_COLS))
        self._trace = self._no_trace

    def step(
        self,
        y: np.ndarray,
        duty_sup: float,
        duty_exh: float,
        time_s: float = 0.0,
        trace_rows: int = 0,
    ) -> int:
        """Advance ``y`` in place by one PWM period; the openings land in :attr:`openings`.

        Args:
            y: state vector (layout.N_STATE), float64, updated in place.
            duty_sup, duty_exh: duties in [0, 1] (not checked here).
            time_s: start time of the period [s], for the error message only.
            trace_rows: if > 0, record up to this many substeps (see :meth:`trace`).

        Returns:
            The substeps taken.

        Raises:
            PlantError: the integrator failed.
        """
        openings = self.openings
        openings[0] = 0
        openings[1] = 0
        self._ntrace[0] = 0
        if trace_rows > 0:
            if self._trace.shape[0] != trace_rows:
                self._trace = np.empty((trace_rows, L.N_TRACE_COLS))
            buf = self._trace
        else:
            buf = self._no_trace
        n = step_period(y, self.p, duty_sup, duty_exh, openings, buf, self._ntrace)
        if n < 0:
            period = round(time_s / self.period_s)
            raise plant_error(n, time_s, period, duty_sup, duty_exh, y)
        return n

    def trace(self) -> np.ndarray:
        """A copy of the substep rows the last traced :meth:`step` recorded.

        Columns: layout.TRACE_TIME (time since the period start), the state
        (layout.TRACE_STATE + slot) and the two coil voltages (layout.TRACE_VOLTAGE).
        """
        return self._trace[: self._ntrace[0]].copy()

    def run(
        self, y: np.ndarray, duties: np.ndarray, time_s: float = 0.0
    ) -> tuple[np.ndarray, np.ndarray, int]:
        """Advance ``y`` in place through a (n, 2) duty sequence in one numba call.

        Args:
            y: state vector (layout.N_STATE), float64, updated in place.
            duties: (n, 2) supply and exhaust duties in [0, 1] (not checked here).
            time_s: start time of the first period [s], for the error message only.

        Returns:
            (states, openings, substeps): (n, N_STATE) state at the end of each period,
            (n, 2) int64 openings in each period, and the substeps taken in total.

        Raises:
            PlantError: the integrator failed (its ``period`` counts from the sequence start).
        """
        duties = np.ascontiguousarray(duties, dtype=np.float64)
        if duties.ndim != 2 or duties.shape[1] != 2:
            raise ValueError(f"duties must have shape (n, 2), got {duties.shape}")
        states = np.empty((len(duties), L.N_STATE))
        openings = np.zeros((len(duties), L.N_VALVES), dtype=np.int64)
        done = np.zeros(1, dtype=np.int64)
        n = step_periods(y, self.p, duties, states, openings, done)
        if n < 0:
            k = int(done[0])
            t = time_s + k * self.period_s
            raise plant_error(n, t, k, duties[k, 0], duties[k, 1], y)
        return states, openings, n
