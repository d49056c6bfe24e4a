"""Settings of a calibration (:class:`FitOptions`), loaded by the package's strict loader."""

from __future__ import annotations

import math
from dataclasses import dataclass

from pneumo_env.calibration import parameters as fp
from pneumo_env.errors import UserError
from pneumo_env.loading import from_mapping
from pneumo_env.validation import check_bool, check_int, check_mapping, check_pair, check_range


@dataclass(frozen=True)
class FitOptions:
    """Settings of :func:`calibrate`."""

    names: tuple[str, ...] = ("static",)
    """Fit parameters (:func:`pneumo_env.calibration.parameters.resolve`)."""
    starts: int = 4
    """Local fits: from the base values and from the ``starts − 1`` best screened points."""
    screen: int = 0
    """Seeded random points whose cost is evaluated to pick the starts (0 = take the first
    ``starts − 1`` random points unscreened). The cost has local minima (a pulse near a
    valve's opening threshold flips, a step error persists over the hold), so this cheap
    global stage matters."""
    seed: int = 0
    """Seed of the random points."""
    start_spread: float = 0.4
    """Random points draw θ uniformly in ±start_spread (log-factor: factors 0.67-1.49)."""
    use_pressure: bool = False
    """Add pressure residuals (needs a ``pressure_pa`` column)."""
    pressure_weight: float | None = None
    """Metres per pascal for the pressure residuals; None = stroke / (P_sup − P_atm)."""
    max_nfev: int = 40
    """Residual evaluations per pass and start (scipy counts the Jacobian's separately)."""
    coarse_diff_step: float = 5e-2
    """Absolute finite-difference step on θ (≈ 5 % on the value) of the first, coarse pass
    of every start: the hybrid plant's output is only piecewise smooth in θ (stiction,
    valve thresholds), and a wide difference sees the trend through the roughness."""
    diff_step: float = 1e-2
    """Absolute finite-difference step on θ of the second pass (polish, and the Jacobian of
    the standard errors); scipy's default (1.5e-8) would only see the roughness."""
    tolerance: float = 1e-5
    """``ftol`` and ``xtol`` of least_squares: stop when the cost or θ changes by less than
    this fraction (θ to 1e-5 is far below its standard error; scipy's 1e-8 would chase
    the roughness until ``max_nfev``)."""
    factor_range: tuple[float, float] = fp.DEFAULT_FACTOR_RANGE
    """Allowed factor on every base value."""

    def __post_init__(self) -> None:
        o = "FitOptions"
        for name, lo in (("starts", 1), ("max_nfev", 1), ("screen", 0)):
            check_int(o, name, getattr(self, name), lo)
        check_int(o, "seed", self.seed, 0)
        for name in ("start_spread", "coarse_diff_step", "diff_step", "tolerance"):
            check_range(o, name, getattr(self, name), 0.0, math.inf, lo_open=True)
        check_bool(o, "use_pressure", self.use_pressure)
        if self.pressure_weight is not None:
            check_range(o, "pressure_weight", self.pressure_weight, 0.0, math.inf, lo_open=True)
        low, high = check_pair(o, "factor_range", self.factor_range, 0.0, math.inf)
        if not 0.0 < low < 1.0 < high:
            raise UserError(
                f"FitOptions.factor_range={self.factor_range!r} must contain 1 strictly inside, "
                "with 0 < low < 1 < high"
            )
        if not self.names or not all(isinstance(n, str) for n in self.names):
            raise UserError(f"FitOptions.names={self.names!r} must be a non-empty list of names")

    @classmethod
    def from_dict(cls, data: dict) -> FitOptions:
        """Build from a mapping (e.g. the ``fit:`` block of a YAML); a string ``names`` is
        one name (or a comma-separated list).

        Raises:
            UserError: (a ``ValueError``) an unknown key (the message lists the valid ones), a
                value of the wrong type or out of range.
        """
        data = check_mapping("FitOptions", "", data)
        if isinstance(data.get("names"), str):
            data["names"] = (data["names"],)
        return from_mapping(cls, data)
