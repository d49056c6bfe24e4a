"""Model validation, thesis 4.1-4.2: relative errors on a fresh log and the Figure 4.1 plot."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pneumo_env.calibration.logs import BenchLog
from pneumo_env.calibration.simulation import initial_state, simulate_log
from pneumo_env.files import savefig
from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L


@dataclass(frozen=True)
class ValidationResult:
    """Errors (4.1), (4.2) of a simulated against a measured position."""

    mean_relative_error: float
    """(1/N) Σ |y − ŷ| / |max y|, (4.1) [-]."""
    max_relative_error: float
    """max |y − ŷ| / |max y|, (4.2) [-]."""
    rms_error_m: float
    n_samples: int
    simulated_position_m: np.ndarray

    def as_dict(self) -> dict[str, float]:
        return {
            "mean_relative_error": self.mean_relative_error,
            "max_relative_error": self.max_relative_error,
            "rms_error_m": self.rms_error_m,
            "n_samples": self.n_samples,
        }


def relative_errors(measured: np.ndarray, simulated: np.ndarray) -> tuple[float, float]:
    """Mean (4.1) and maximum (4.2) relative error, normalised by |max y| of the measurement.

    Raises:
        ValueError: shapes differ, or the measurement is identically zero.
    """
    y, yh = np.asarray(measured, float), np.asarray(simulated, float)
    if y.shape != yh.shape or y.ndim != 1 or y.size == 0:
        raise ValueError(f"measured {y.shape} and simulated {yh.shape} must be equal 1-D shapes")
    scale = abs(np.max(y))
    if scale == 0.0:
        raise ValueError("max y = 0: the relative errors (4.1), (4.2) are undefined")
    e = np.abs(y - yh) / scale
    return float(np.mean(e)), float(np.max(e))


def validate_params(params: PlantParams, log: BenchLog) -> ValidationResult:
    """Simulate ``log``'s duties on ``params`` (from its first row) and score the position."""
    p0 = None if log.pressure_pa is None else log.pressure_pa[0]
    states = simulate_log(params, log.duties, initial_state(params, log.position_m[0], p0))
    x = states[:, L.X_CYL]
    mean, mx = relative_errors(log.position_m, x)
    rms = float(np.sqrt(np.mean((log.position_m - x) ** 2)))
    return ValidationResult(mean, mx, rms, len(log), x)


def plot_validation(
    log: BenchLog,
    simulated_position_m: np.ndarray,
    path: str | Path,
    title: str = "Simulated and measured position",
    result: ValidationResult | None = None,
) -> Path:
    """Figure 4.1 layout: measured and simulated position over time; duties beneath."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, ax_u) = plt.subplots(
        2, 1, figsize=(10, 6), sharex=True, gridspec_kw={"height_ratios": (3, 1)}
    )
    t = log.time_s - log.time_s[0]
    ax.plot(t, log.position_m * 1e3, color="tab:blue", lw=1.0, label="measured")
    ax.plot(t, simulated_position_m * 1e3, color="tab:red", lw=1.0, ls="--", label="simulated")
    ax.set_ylabel("piston position x_cyl [mm]")
    if result is not None:
        title += (
            f"  (mean rel. error {result.mean_relative_error:.1%}, "
            f"max {result.max_relative_error:.1%})"
        )
    ax.set_title(title)
    ax.legend(loc="upper right")
    ax.grid(alpha=0.3)
    ax_u.plot(t, log.duties[:, 0] * 100, color="tab:green", lw=0.8, label="u_pwm,sup")
    ax_u.plot(t, log.duties[:, 1] * 100, color="tab:orange", lw=0.8, label="u_pwm,exh")
    ax_u.set_ylabel("duty [%]")
    ax_u.set_xlabel("time [s]")
    ax_u.legend(loc="upper right", fontsize=8)
    ax_u.grid(alpha=0.3)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    savefig(fig, path, dpi=110)
    plt.close(fig)
    return path
