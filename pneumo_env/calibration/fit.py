"""Calibration by least squares, thesis 3.1-3.3: minimise V_N(θ) = ½ Σ ε_i(θ)² (3.1).

The residual (3.2) is ε_i = y(t_i) − ŷ(t_i, θ): measured minus simulated piston position
[m] at the start of every logged period, optionally followed by pressure residuals scaled
into metres by ``pressure_weight`` (default stroke / (P_sup − P_atm), so 1 % of the
pressure range weighs as much as 1 % of the stroke). θ holds log-factors on the base
values (:mod:`.parameters`), so every parameter is dimensionless and O(1) and stays
positive. :func:`scipy.optimize.least_squares` (trust-region reflective with bounds)
runs from the base values and seeded random points, each in two passes with an absolute
forward-difference Jacobian (coarse, then fine: the hybrid plant is only piecewise
smooth in θ); the simulation is one numba loop over the log's periods
(:func:`.simulation.simulate_log_array`). The best start is reported with

* standard errors from the Jacobian, cov(θ) = σ² (JᵀJ)⁻¹ with σ² = 2 V_N / (N − p),
  mapped to the parameter values by the delta method (σ_value = value · σ_θ);
* the correlation matrix of θ (|ρ| near 1 = the pair is not separately identifiable);
* the cost V_N, the solver's status and whether it converged.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial

import numpy as np
from scipy.optimize import least_squares

from pneumo_env.calibration import identifiability as ident
from pneumo_env.calibration import parameters as fp
from pneumo_env.calibration.logs import BenchLog
from pneumo_env.calibration.options import FitOptions
from pneumo_env.calibration.progress import Progress, duration_text
from pneumo_env.calibration.simulation import initial_state, simulate_log_array
from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.physics.run import PlantError


@dataclass
class FitResult:
    """Outcome of :func:`calibrate` (the best start)."""

    params: PlantParams
    names: list[str]
    theta: np.ndarray
    values: np.ndarray
    """Fitted value of each parameter (its first field)."""
    base_values: np.ndarray
    std: np.ndarray
    """Standard error of each value (delta method from cov(θ))."""
    correlation: np.ndarray
    cov_theta: np.ndarray
    """cov(θ) = σ² (JᵀJ)⁻¹ of the log-factors."""
    cost: float
    """V_N(θ̂) of (3.1) [m²]."""
    sigma2: float
    """σ² = 2 V_N / (N − p) [m²]: the residual variance."""
    n_residuals: int
    status: int
    message: str
    converged: bool
    at_bound: list[str]
    nfev: int
    starts: list[dict] = field(default_factory=list)
    identifiable: bool = True
    """False if the Jacobian at the fitted values is rank deficient at the resolution of
    :mod:`.identifiability` (then no parameter file is written)."""
    identifiability: str = ""
    """Why the fit is not identifiable (empty if it is)."""

    def table(self) -> list[dict]:
        """One row per parameter: name, base, fitted, std, relative std."""
        return [
            {
                "name": n,
                "base": float(b),
                "fitted": float(v),
                "std": float(s),
                "rel_std": float(s / v) if v else math.nan,
            }
            for n, b, v, s in zip(self.names, self.base_values, self.values, self.std, strict=True)
        ]

    def derived(self) -> list[dict]:
        """Identifiable combinations with their standard errors (delta method on θ).

        With both A_p and x_0 fitted, the force (2.13) at the seat depends on
        A_p / x_0² far more than on either alone (their correlation is typically
        > 0.99), so that ratio, the "magnetic strength", is what a position log pins down.
        """
        out = []
        idx = {n: j for j, n in enumerate(self.names)}
        for a, x in (
            ("pole_area_m2", "air_gap_m"),
            ("supply.pole_area_m2", "supply.air_gap_m"),
            ("exhaust.pole_area_m2", "exhaust.air_gap_m"),
        ):
            if a in idx and x in idx:
                c = np.zeros(len(self.names))
                c[idx[a]], c[idx[x]] = 1.0, -2.0
                v = self.values[idx[a]] / self.values[idx[x]] ** 2
                rel = math.sqrt(max(float(c @ self.cov_theta @ c), 0.0))
                prefix = a.split(".")[0] + "." if "." in a else ""
                out.append(
                    {
                        "name": f"{prefix}pole_area_m2/air_gap_m^2",
                        "unit": "-",
                        "fitted": v,
                        "std": v * rel,
                        "rel_std": rel,
                    }
                )
        return out


class LogResiduals:
    """ε(θ) of (3.2) for one bench log; callable for :func:`least_squares`."""

    def __init__(
        self,
        base: PlantParams,
        fit: list[fp.FitParameter],
        log: BenchLog,
        use_pressure: bool = False,
        pressure_weight: float | None = None,
    ) -> None:
        if use_pressure and log.pressure_pa is None:
            raise ValueError(f"{log.source}: use_pressure needs a 'pressure_pa' column")
        self.base, self.fit, self.log = base, fit, log
        self.duties = np.ascontiguousarray(log.duties, dtype=np.float64)
        self.use_pressure = use_pressure
        if pressure_weight is None:
            pressure_weight = base.cylinder.stroke_m / (
                base.supply_pressure_pa - base.atmospheric_pressure_pa
            )
        self.pressure_weight = pressure_weight
        self.n = len(log) * (2 if use_pressure else 1)
        self._last: tuple[np.ndarray, np.ndarray] | None = None
        self.on_simulate: Callable[[], None] | None = None
        """Called after every simulation of the log (progress reporting)."""

    def params(self, theta: np.ndarray) -> PlantParams:
        return fp.apply(self.base, self.fit, theta)

    def simulate(self, params: PlantParams) -> np.ndarray | None:
        """States at every row, or None if the integrator failed."""
        p0 = self.log.pressure_pa[0] if self.log.pressure_pa is not None else None
        y = initial_state(params, self.log.position_m[0], p0)
        try:
            return simulate_log_array(params.to_array(), self.duties, y)
        except PlantError:
            return None

    def __call__(self, theta: np.ndarray) -> np.ndarray:
        theta = np.asarray(theta, dtype=float)
        if self._last is not None and np.array_equal(theta, self._last[0]):
            return self._last[1].copy()
        r = self._evaluate(theta)
        self._last = (theta.copy(), r)
        return r.copy()

    def jacobian(self, theta: np.ndarray, step: float, lo: np.ndarray, hi: np.ndarray):
        """Forward differences with an *absolute* step on θ, turned inward at a bound.

        (scipy's relative ``diff_step`` falls back to ≈1.5e-8 at θ_j = 0, the base values,
        where it only sees the integrator's event-location roughness.)
        """
        theta = np.asarray(theta, dtype=float)
        f0 = self(theta)
        jac = np.empty((f0.size, theta.size))
        for j in range(theta.size):
            h = step if theta[j] + step <= hi[j] else -step
            t = theta.copy()
            t[j] += h
            jac[:, j] = (self._evaluate(t) - f0) / h
        return jac

    def _evaluate(self, theta: np.ndarray) -> np.ndarray:
        if self.on_simulate is not None:
            self.on_simulate()
        try:
            states = self.simulate(self.params(theta))
        except ValueError:  # a combination PlantParams rejects
            states = None
        if states is None:  # a failed run costs a full stroke per sample
            return np.full(self.n, self.base.cylinder.stroke_m)
        r = self.log.position_m - states[:, L.X_CYL]
        if self.use_pressure:
            r = np.concatenate(
                [r, (self.log.pressure_pa - states[:, L.P_CYL]) * self.pressure_weight]
            )
        return r


def covariance(jac: np.ndarray, cost: float) -> tuple[np.ndarray, float]:
    """cov(θ) = σ² (JᵀJ)⁻¹ with σ² = 2 V_N / (N − p).

    If JᵀJ is singular the pseudo-inverse is used and the variance of every parameter in
    its null space is +inf (not the pseudo-inverse's 0: the data say nothing about it).
    """
    n, p = jac.shape
    sigma2 = 2.0 * cost / max(n - p, 1)
    jtj = jac.T @ jac
    try:
        inv = np.linalg.inv(jtj)
        if not np.all(np.isfinite(inv)):
            raise np.linalg.LinAlgError
    except np.linalg.LinAlgError:
        inv = np.linalg.pinv(jtj)
        _, s, vt = np.linalg.svd(jac, full_matrices=False)
        null = vt[s <= 1e-12 * max(float(s[0]) if s.size else 0.0, 1e-300)]
        unknown = np.any(np.abs(null) > 1e-9, axis=0)
        inv[unknown, unknown] = np.inf
    return sigma2 * inv, sigma2


def correlation(cov: np.ndarray) -> np.ndarray:
    d = np.sqrt(np.clip(np.diag(cov), 1e-300, None))
    return np.clip(cov / np.outer(d, d), -1.0, 1.0)


def _screened_starts(
    res_fn: LogResiduals, lo: np.ndarray, hi: np.ndarray, opt: FitOptions
) -> list[np.ndarray]:
    """The ``starts − 1`` lowest-cost of ``screen`` seeded random points (inside the bounds)."""
    if opt.starts <= 1:
        return []
    rng = np.random.default_rng(opt.seed)
    n = max(opt.screen, opt.starts - 1)
    pts = rng.uniform(-opt.start_spread, opt.start_spread, (n, len(lo)))
    pts = np.clip(pts, lo + 1e-9, hi - 1e-9)
    if opt.screen <= 0:
        return list(pts[: opt.starts - 1])
    costs = [float(np.sum(res_fn(x) ** 2)) for x in pts]
    return [pts[i] for i in np.argsort(costs)[: opt.starts - 1]]


def calibrate(
    log: BenchLog,
    base: PlantParams,
    options: FitOptions | None = None,
    progress: Callable[[str], None] | None = None,
) -> FitResult:
    """Fit the parameters named in ``options`` to ``log``, starting from ``base``.

    Args:
        log: a validated bench log (:func:`pneumo_env.calibration.logs.load_log`).
        base: the parameter set the fit starts from; unfitted parameters are kept.
        options: fit settings (default :class:`FitOptions`).
        progress: called with one line of text: the time estimate before the fit (from the
            timed Jacobian at the start), one line per pass and start, and a line every
            :data:`PROGRESS_INTERVAL_S` within a long pass. None: silent.

    Returns:
        The best start's :class:`FitResult`: the lowest-cost start among those that
        converged (stopped on ``ftol``/``xtol``/``gtol``), else the lowest-cost one, with
        ``converged`` False (every start stopped on ``max_nfev`` or has a non-finite cost).
        ``identifiable`` is False (and ``identifiability`` says why) if the Jacobian at the
        fitted values is rank deficient (:mod:`.identifiability`).

    Raises:
        NotIdentifiableError: (a ``UserError``) before any fitting, if the log has too few rows,
            no duty, no motion, or a rank-deficient Jacobian at the start.
    """
    opt = options or FitOptions()
    fit = fp.resolve(list(opt.names))
    names = [p.name for p in fit]
    stroke = base.cylinder.stroke_m
    ident.check_log(log, names, stroke)
    lo, hi = fp.bounds(base, fit, opt.factor_range)
    prog = Progress(progress)
    res_fn = LogResiduals(base, fit, log, opt.use_pressure, opt.pressure_weight)
    res_fn.on_simulate = prog.simulated
    res_fn(np.zeros(len(fit)))  # the first simulation also loads the compiled kernel
    t = time.perf_counter()
    jac0 = res_fn.jacobian(np.zeros(len(fit)), opt.coarse_diff_step, lo, hi)  # p more
    per_sim = (time.perf_counter() - t) / len(fit)
    ident.check_jacobian(jac0, names, stroke, log.source)
    most = opt.starts * 2 * opt.max_nfev * (len(fit) + 1) + opt.screen
    prog.say(
        f"fitting {len(fit)} parameter(s) to {len(log)} rows: one simulation of the log takes "
        f"{per_sim:.3g} s; the fit runs at most {most} simulations ({opt.starts} start(s) × 2 "
        f"passes × max_nfev {opt.max_nfev} × {len(fit) + 1}), at most about "
        f"{duration_text(most * per_sim)}"
    )
    starts = [np.zeros(len(fit)), *_screened_starts(res_fn, lo, hi, opt)]
    best, best_key, summary = None, (True, math.inf), []
    for i, x0 in enumerate(starts):
        r = x0
        for label, step in (("coarse", opt.coarse_diff_step), ("fine", opt.diff_step)):
            r = least_squares(
                res_fn,
                getattr(r, "x", r),
                jac=partial(res_fn.jacobian, step=step, lo=lo, hi=hi),
                bounds=(lo, hi),
                method="trf",
                x_scale=1.0,
                max_nfev=opt.max_nfev,
                ftol=opt.tolerance,
                xtol=opt.tolerance,
            )
            prog.say(
                f"start {i + 1}/{len(starts)}, {label} pass: cost {r.cost:.4g} m², status "
                f"{r.status}; {prog.simulations} simulations, "
                f"{time.perf_counter() - prog.t0:.0f} s elapsed"
            )
        summary.append(
            {
                "start": x0.tolist(),
                "cost": float(r.cost),
                "status": int(r.status),
                "nfev": int(r.nfev),
            }
        )
        # a converged start beats any that ran out of evaluations; then the lower cost
        key = (r.status <= 0 or not math.isfinite(r.cost), r.cost)
        if best is None or key < best_key:
            best, best_key = r, key
    cov, sigma2 = covariance(best.jac, best.cost)
    theta = best.x
    base_v = fp.base_values(base, fit)
    vals = base_v * np.exp(theta)
    std = vals * np.sqrt(np.clip(np.diag(cov), 0.0, None))
    at_bound = [
        p.name for p, t, a, b in zip(fit, theta, lo, hi, strict=True) if min(t - a, b - t) < 1e-6
    ]
    converged = bool(best.status > 0 and math.isfinite(best.cost))
    problem = ident.rank_problem(best.jac, names, stroke)
    return FitResult(
        params=res_fn.params(theta),
        names=names,
        theta=theta,
        values=vals,
        base_values=base_v,
        std=std,
        correlation=correlation(cov),
        cov_theta=cov,
        cost=float(best.cost),
        sigma2=float(sigma2),
        n_residuals=int(best.fun.size),
        status=int(best.status),
        message=str(best.message),
        converged=converged,
        at_bound=at_bound,
        nfev=int(best.nfev),
        starts=summary,
        identifiable=problem is None,
        identifiability=problem or "",
    )
