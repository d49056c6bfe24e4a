"""Can this log determine these parameters? Checks before and after a fit (thesis 3.1-3.3).

A least-squares fit always "converges" somewhere; on a log that carries no information on a
parameter it converges to the starting value, with a standard error of 0 from the
pseudo-inverse. These checks refuse such a fit (``calibrate`` exits with code 2, writes no
parameter file) and say what is missing:

* **samples**: at least :data:`MIN_ROWS` rows and :data:`ROWS_PER_PARAMETER` rows per fitted
  parameter;
* **excitation**: some duty on a valve, and a piston that moves over at least
  :data:`MIN_MOTION_FRACTION` of the stroke;
* **rank**: the Jacobian J = ∂ŷ/∂θ of the simulated positions [m] with respect to the
  log-factors θ (:mod:`.fit`) must have full numerical rank *at the position resolution*:
  along the weakest direction v of θ (the last right singular vector, singular value
  s_min) the linearised standard error of θ is σ / s_min. With σ the reference resolution
  :data:`RESOLUTION_FRACTION` × stroke (30 µm on the 30 mm stroke: the step of a 10-bit
  sensor, 29 µm), the fit is refused if σ / s_min > :data:`MAX_LOG_FACTOR_STD` = 1, i.e. if
  the log cannot tell apart values a factor e (2.7×) apart along some combination of the
  parameters. Equivalently: cond(J) is not judged alone, s_min must exceed σ in metres.
  The check runs on the Jacobian at the start (before the fit: nothing is spent on a
  hopeless fit) and at the fitted values.

On the synthetic 24 s step log of the tests (1200 rows) s_min/σ is ≈ 25 for the ``static``
group and ≈ 1.9 for ``all``; a 60-row log gives ≈ 0.004 (static), a log without duty 0.
"""

from __future__ import annotations

import numpy as np

from pneumo_env.calibration.logs import BenchLog
from pneumo_env.errors import UserError

MIN_ROWS = 50
"""Fewest rows (1 s at 50 Hz; one bench step with its rest takes up to 33 periods)."""
ROWS_PER_PARAMETER = 10
"""Fewest rows per fitted parameter."""
MIN_MOTION_FRACTION = 0.02
"""Smallest span of the measured position [fraction of the stroke] (0.6 mm on 30 mm)."""
RESOLUTION_FRACTION = 1e-3
"""Reference position resolution σ [fraction of the stroke] of the rank check."""
MAX_LOG_FACTOR_STD = 1.0
"""Largest accepted standard error σ / s_min of a log-factor combination (1 = a factor e)."""

ADVICE = (
    "log a longer experiment that moves the piston over the stroke with both valves "
    "(steps as in thesis 3.3, e.g. make-logs), or fit fewer parameters (--fit)"
)


class NotIdentifiableError(UserError):
    """The log cannot determine the fitted parameters; the message says what is missing."""


def check_log(log: BenchLog, names: list[str], stroke_m: float) -> None:
    """Samples and excitation of ``log`` for fitting ``names`` (no simulation).

    Raises:
        NotIdentifiableError: too few rows, no duty on either valve, or no motion.
    """
    n, p = len(log), len(names)
    need = max(MIN_ROWS, ROWS_PER_PARAMETER * p)
    if n < need:
        raise NotIdentifiableError(
            f"{log.source}: {n} rows are too few to fit {p} parameter(s): need at least "
            f"{need} ({MIN_ROWS} rows, and {ROWS_PER_PARAMETER} per parameter); {ADVICE}"
        )
    if not np.any(log.duties > 0.0):
        raise NotIdentifiableError(
            f"{log.source}: no valve is ever driven (every duty is 0): the log carries no "
            f"information on the plant; {ADVICE}"
        )
    span = float(np.ptp(log.position_m))
    if span < MIN_MOTION_FRACTION * stroke_m:
        raise NotIdentifiableError(
            f"{log.source}: the piston does not move (position span {span * 1e3:.3g} mm < "
            f"{MIN_MOTION_FRACTION * stroke_m * 1e3:.3g} mm, {MIN_MOTION_FRACTION:.0%} of the "
            f"stroke): the log carries no information on the valves and the flow; {ADVICE}"
        )


def rank_problem(jac: np.ndarray, names: list[str], stroke_m: float) -> str | None:
    """Why the Jacobian ``jac`` (n × p, metres per unit log-factor) is rank deficient at the
    reference resolution, or None if it is not.

    The message names the parameters with no measurable effect (their column alone gives a
    standard error > :data:`MAX_LOG_FACTOR_STD`) or, else, the combination that cannot be
    determined.
    """
    sigma = RESOLUTION_FRACTION * stroke_m
    jac = np.asarray(jac, dtype=float)
    if not np.all(np.isfinite(jac)):
        return "the sensitivity of the simulated position is not finite"
    _, s, vt = np.linalg.svd(jac, full_matrices=False)
    s_min = float(s[-1]) if s.size else 0.0
    if s_min > 0.0 and sigma / s_min <= MAX_LOG_FACTOR_STD:
        return None
    norms = np.linalg.norm(jac, axis=0)
    dead = [n for n, c in zip(names, norms, strict=True) if c * MAX_LOG_FACTOR_STD < sigma]
    if dead:
        what = f"no measurable effect of {', '.join(dead)} on the simulated position"
    else:
        v = vt[-1]
        terms = [f"{v[j]:+.2f}·{names[j]}" for j in np.argsort(-np.abs(v)) if abs(v[j]) >= 0.2]
        what = f"the combination {' '.join(terms)} (log-factors) cannot be told apart"
    ratio = "inf" if s_min == 0.0 else f"{sigma / s_min:.3g}"
    return (
        f"{what}: the weakest direction has a standard error of {ratio} in log-factor at a "
        f"{sigma * 1e6:.0f} µm position resolution (allowed {MAX_LOG_FACTOR_STD:g}); {ADVICE}"
    )


def check_jacobian(jac: np.ndarray, names: list[str], stroke_m: float, source: str) -> None:
    """Raise :class:`NotIdentifiableError` if :func:`rank_problem` finds one."""
    problem = rank_problem(jac, names, stroke_m)
    if problem is not None:
        raise NotIdentifiableError(
            f"{source}: the log cannot identify the fit parameters: {problem}"
        )
