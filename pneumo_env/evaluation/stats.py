"""Statistics over evaluation seeds: means with Student-t confidence intervals, paired
comparisons of two policies on the same seeds, and number formatting for tables.

Conventions (docs/metrics.md, "Statistics"):

* NaN values are left out and ``n`` counts the values used (a metric can be undefined on a
  seed, e.g. the error of a reference band the seed never visits).
* When every value is equal (a deterministic policy on a deterministic plant) the mean is that
  value and the interval has exactly zero width; it is never computed as a float sum that
  leaves a spread of 1e-17.
* With one value the interval is undefined: ``half_width`` is NaN.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import stats as _scipy_stats

CONFIDENCE = 0.95
"""Default two-sided confidence level."""
RELATIVE_ZERO_WIDTH = 1e-12
"""The formatters print no spread when half_width <= this × |mean| (rounding noise)."""


@dataclass(frozen=True, slots=True)
class MeanCI:
    """Mean of ``n`` values with a two-sided Student-t confidence interval."""

    mean: float
    half_width: float
    """t_{(1+c)/2, n−1} · s / √n; 0 exactly when all values are equal; NaN for n < 2."""
    std: float
    """Sample standard deviation (ddof = 1); 0 when all values are equal; NaN for n < 2."""
    n: int
    confidence: float = CONFIDENCE

    @property
    def low(self) -> float:
        return self.mean - self.half_width

    @property
    def high(self) -> float:
        return self.mean + self.half_width


def t_quantile(confidence: float, dof: int) -> float:
    """The two-sided Student-t factor t_{(1+c)/2, dof} (e.g. 2.262 for c = 0.95, dof = 9)."""
    if not 0.0 < confidence < 1.0 or dof < 1:
        raise ValueError(f"confidence={confidence!r} must be in (0, 1) and dof={dof!r} >= 1")
    return float(_scipy_stats.t.ppf(0.5 + confidence / 2.0, dof))


def _values(values: Any) -> np.ndarray:
    v = np.asarray(values, dtype=np.float64).ravel()
    return v[~np.isnan(v)]


def mean_ci(values: Any, confidence: float = CONFIDENCE) -> MeanCI:
    """Mean and Student-t confidence interval of ``values`` (NaNs left out).

    Args:
        values: one value per seed.
        confidence: two-sided level in (0, 1).
    """
    v = _values(values)
    n = int(v.size)
    if n == 0:
        return MeanCI(math.nan, math.nan, math.nan, 0, confidence)
    if np.all(v == v[0]):
        return MeanCI(float(v[0]), 0.0 if n > 1 else math.nan, 0.0 if n > 1 else math.nan, n,
                      confidence)  # fmt: skip
    mean = float(np.mean(v))
    std = float(np.std(v, ddof=1))
    return MeanCI(mean, t_quantile(confidence, n - 1) * std / math.sqrt(n), std, n, confidence)


@dataclass(frozen=True, slots=True)
class PairedComparison:
    """Policy A against policy B on the same seeds: difference A − B and win/tie/loss counts."""

    difference: MeanCI
    """Mean and confidence interval of A − B over the paired seeds."""
    wins: int
    """Seeds where A is better than B by more than ``tie_tolerance``."""
    ties: int
    losses: int
    lower_is_better: bool
    tie_tolerance: float

    @property
    def n(self) -> int:
        return self.difference.n

    @property
    def significant(self) -> bool:
        """Whether the interval of A − B excludes 0 (False when it is undefined)."""
        d = self.difference
        return bool(d.half_width == d.half_width and (d.low > 0.0 or d.high < 0.0))


def _pairs(a: Any, b: Any) -> tuple[np.ndarray, np.ndarray]:
    if isinstance(a, Mapping) or isinstance(b, Mapping):
        if not (isinstance(a, Mapping) and isinstance(b, Mapping)):
            raise ValueError("paired_comparison: give two mappings seed -> value or two arrays")
        if set(a) != set(b):
            raise ValueError(
                f"paired_comparison: seeds differ; only in A: {sorted(set(a) - set(b))}, "
                f"only in B: {sorted(set(b) - set(a))}"
            )
        keys = sorted(a)
        a, b = [a[k] for k in keys], [b[k] for k in keys]
    x = np.asarray(a, dtype=np.float64).ravel()
    y = np.asarray(b, dtype=np.float64).ravel()
    if x.shape != y.shape:
        raise ValueError(f"paired_comparison: A has {x.size} values, B has {y.size}")
    keep = ~(np.isnan(x) | np.isnan(y))
    return x[keep], y[keep]


def paired_comparison(
    a: Sequence[float] | Mapping[Any, float],
    b: Sequence[float] | Mapping[Any, float],
    *,
    lower_is_better: bool = True,
    tie_tolerance: float = 0.0,
    confidence: float = CONFIDENCE,
) -> PairedComparison:
    """Compare policy A with policy B on the same seeds.

    Args:
        a, b: a metric per seed, as two equal-length arrays in the same seed order or as two
            mappings seed -> value with the same seeds. Pairs with a NaN on either side are
            left out.
        lower_is_better: True for errors and opening counts.
        tie_tolerance: |A − B| <= this is a tie (in the metric's unit).
        confidence: two-sided level of the interval of A − B.
    """
    if not tie_tolerance >= 0.0:
        raise ValueError(f"tie_tolerance={tie_tolerance!r} must be >= 0")
    x, y = _pairs(a, b)
    diff = x - y
    better = -diff if lower_is_better else diff
    ties = int(np.count_nonzero(np.abs(diff) <= tie_tolerance))
    wins = int(np.count_nonzero(better > tie_tolerance))
    return PairedComparison(
        difference=mean_ci(diff, confidence),
        wins=wins,
        ties=ties,
        losses=int(diff.size) - wins - ties,
        lower_is_better=lower_is_better,
        tie_tolerance=float(tie_tolerance),
    )


# ---------------------------------------------------------------------------- formatting
def _decimals_for(value: float, digits: int) -> int:
    """Decimal places that show ``value`` with ``digits`` significant digits (>= 0)."""
    if value == 0.0 or not math.isfinite(value):
        return max(0, digits - 1)
    return max(0, digits - 1 - math.floor(math.log10(abs(value))))


def format_number(value: Any, digits: int = 3) -> str:
    """``value`` with ``digits`` significant digits, never in exponent notation.

    Integers print in full; NaN/None prints "–", ±inf "∞"/"-∞". Numbers of ``digits`` or
    more integer digits print as rounded integers (14052.3 prints 14052).
    """
    if value is None:
        return "–"
    if isinstance(value, (bool, np.bool_)):
        return str(bool(value))
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    x = float(value)
    if math.isnan(x):
        return "–"
    if math.isinf(x):
        return "∞" if x > 0 else "-∞"
    return _fixed(x, _decimals_for(x, digits))


def _fixed(x: float, decimals: int) -> str:
    """``x`` with ``decimals`` decimal places; a negative number that rounds to 0 loses its sign."""
    text = f"{x:.{decimals}f}"
    return text.lstrip("-") if float(text) == 0.0 else text


def format_mean_ci(ci: MeanCI, digits: int = 2) -> str:
    """ "mean ± half-width": the half-width to ``digits`` significant digits and the mean to
    the same decimal place; only the mean (to ``digits + 1`` significant digits) when the
    width is zero, rounding noise (<= :data:`RELATIVE_ZERO_WIDTH`·|mean|) or undefined (n < 2).
    """
    w, m = ci.half_width, ci.mean
    if not math.isfinite(m) or not math.isfinite(w) or w <= RELATIVE_ZERO_WIDTH * abs(m):
        return format_number(m, digits + 1)
    decimals = _decimals_for(w, digits)
    return f"{_fixed(m, decimals)} ± {_fixed(w, decimals)}"


def format_paired(comparison: PairedComparison, digits: int = 2) -> str:
    """ "Δ mean ± half-width, W/T/L w/t/l" for a :class:`PairedComparison` (Δ = A − B)."""
    c = comparison
    return f"{format_mean_ci(c.difference, digits)} (W/T/L {c.wins}/{c.ties}/{c.losses})"


# ------------------------------------------------------------------------------- tables
def summarize(
    rows: Sequence[Mapping[str, Any]],
    keys: Sequence[str],
    by: str = "policy",
    confidence: float = CONFIDENCE,
) -> list[dict[str, Any]]:
    """Group ``rows`` by ``row[by]`` (first-seen order) and summarise each key over the group.

    Returns:
        One dict per group: ``by``, ``runs`` (rows in the group) and per key a :class:`MeanCI`
        under the key itself (rows lacking the key are skipped).
    """
    groups: dict[Any, list[Mapping[str, Any]]] = {}
    for row in rows:
        groups.setdefault(row[by], []).append(row)
    out = []
    for name, group in groups.items():
        summary: dict[str, Any] = {by: name, "runs": len(group)}
        for key in keys:
            summary[key] = mean_ci([g[key] for g in group if key in g], confidence)
        out.append(summary)
    return out


def markdown_ci_table(
    summaries: Sequence[Mapping[str, Any]],
    columns: Sequence[tuple[str, str]],
    first: str = "policy",
    digits: int = 2,
) -> str:
    """A Markdown table of :func:`summarize` output: each cell "mean ± 95 % half-width"."""
    lines = [
        f"| {first} | n | " + " | ".join(label for _, label in columns) + " |",
        "|---" * (len(columns) + 2) + "|",
    ]
    for s in summaries:
        cells = []
        for key, _ in columns:
            v = s.get(key)
            cells.append(format_mean_ci(v, digits) if isinstance(v, MeanCI) else format_number(v))
        lines.append(f"| {s.get(first, '')} | {s.get('runs', '')} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
