"""Tracking metrics: thesis (4.1), (4.2), RMS, openings and step-response figures.

Positions and references are in fractions of the stroke, sampled once per PWM period.
:func:`trajectory_metrics` computes every metric of one trajectory into a flat dict; each
key's definition and normalisation is in docs/metrics.md.

Note: (4.1) and (4.2) divide by the largest reference of the run (|max y|), so a run whose
reference peaks at 0.8 of stroke reports errors 1.25× those of the same errors on a run that
peaks at 1.0. They are kept as the thesis defines them; ``mean_abs_error_pct`` and
``max_abs_error_pct`` are the same errors in % of stroke, comparable across references.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np


def _pair(reference: np.ndarray, position: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    r = np.asarray(reference, dtype=np.float64).ravel()
    y = np.asarray(position, dtype=np.float64).ravel()
    if r.shape != y.shape or r.size == 0:
        raise ValueError(f"reference {r.shape} and position {y.shape} must be equal, non-empty")
    return r, y


def _scale(r: np.ndarray, normaliser: float | None) -> float:
    scale = float(np.max(np.abs(r))) if normaliser is None else float(normaliser)
    if not scale > 0.0:
        raise ValueError(f"normaliser {scale!r} must be > 0 (max |reference| is zero?)")
    return scale


def mean_relative_error(
    reference: np.ndarray, position: np.ndarray, normaliser: float | None = None
) -> float:
    """(4.1): (1/N)·Σ|y_i − ŷ_i| / |max y| with y the reference and ŷ the position.

    Args:
        reference, position: equal-length samples.
        normaliser: |max y| to divide by (default: max |reference| of these samples).
    """
    r, y = _pair(reference, position)
    return float(np.mean(np.abs(r - y)) / _scale(r, normaliser))


def max_relative_error(
    reference: np.ndarray, position: np.ndarray, normaliser: float | None = None
) -> float:
    """(4.2): max_i |y_i − ŷ_i| / |max y|."""
    r, y = _pair(reference, position)
    return float(np.max(np.abs(r - y)) / _scale(r, normaliser))


def rms_error(reference: np.ndarray, position: np.ndarray) -> float:
    """Root-mean-square error [fraction of stroke]."""
    r, y = _pair(reference, position)
    return float(np.sqrt(np.mean((r - y) ** 2)))


def window_slice(time_s: np.ndarray, start_s: float, stop_s: float) -> slice:
    """Index slice of samples with start_s <= t < stop_s (time ascending)."""
    t = np.asarray(time_s)
    return slice(int(np.searchsorted(t, start_s, "left")), int(np.searchsorted(t, stop_s, "left")))


def step_response(
    time_s: np.ndarray,
    position: np.ndarray,
    start: float,
    target: float,
    band: float = 0.02,
    tail_s: float = 0.5,
) -> dict[str, float]:
    """Settling time, overshoot and steady-state error of one step response.

    Args:
        time_s: sample times from the step instant (t = 0 at the step).
        position: piston position [fraction of stroke].
        start, target: position before the step and the reference after it.
        band: settling band, |y − target| <= band [fraction of stroke].
        tail_s: the steady-state error is the mean |target − y| over the last ``tail_s``.

    Returns:
        ``settling_time_s`` (inf if never settled), ``overshoot`` (beyond the target in
        the step's direction, fraction of |target − start|), ``steady_state_error``.
    """
    t = np.asarray(time_s, dtype=np.float64)
    y = np.asarray(position, dtype=np.float64)
    err = np.abs(target - y)
    outside = np.nonzero(err > band)[0]
    if outside.size == 0:
        settling = 0.0
    elif outside[-1] == len(y) - 1:
        settling = float("inf")
    else:
        settling = float(t[outside[-1] + 1] - t[0])
    size = target - start
    beyond = (y - target) * np.sign(size) if size != 0 else np.abs(y - target)
    overshoot = float(max(0.0, beyond.max()) / abs(size)) if size != 0 else float(beyond.max())
    tail = y[t >= t[-1] - tail_s]
    return {
        "settling_time_s": settling,
        "overshoot": overshoot,
        "steady_state_error": float(np.mean(np.abs(target - tail))),
    }


# ------------------------------------------------------------------ all metrics of a run
THESIS_WINDOWS_S = ((0.0, 40.0), (1260.0, 1360.0))
"""The time windows of thesis Table 6.2 [s] (meaningful for the thesis cycle only)."""
ZERO_BAND_MAX = 1e-3
"""A reference at or below this is in the "zero" band [fraction of stroke]."""
REFERENCE_BANDS = (
    ("zero", -math.inf, ZERO_BAND_MAX),
    ("below_0.1", ZERO_BAND_MAX, 0.1),
    ("0.1-0.5", 0.1, 0.5),
    ("0.5-0.9", 0.5, 0.9),
    ("above_0.9", 0.9, math.inf),
)
"""(name, low, high) [fraction of stroke]: "zero" is r <= high, "below_0.1" is low < r < high,
the others low <= r < high; every sample is in exactly one band."""
END_STOP_TOLERANCE = 0.005
"""The piston is "at an end stop" within this of 0 or of full stroke [fraction of stroke]
(0.15 mm of the 30 mm stroke)."""
END_STOP_MARGIN = 0.02
"""... and "the reference is not there" when it is farther than this from that stop
[fraction of stroke]."""


def static_mask(reference: np.ndarray, settle_steps: int) -> np.ndarray:
    """True where the reference equals each of its previous ``settle_steps`` samples (the
    first sample counts as a change): a hold of the reference, ``settle_steps`` after it began."""
    r = np.asarray(reference)
    moved = np.concatenate([[True], r[1:] != r[:-1]])
    since = np.zeros(r.size, dtype=np.int64)
    for k in range(1, r.size):
        since[k] = 0 if moved[k] else since[k - 1] + 1
    return since >= settle_steps


def band_masks(reference: np.ndarray) -> dict[str, np.ndarray]:
    """Boolean mask of each :data:`REFERENCE_BANDS` band; every sample is in exactly one."""
    r = np.asarray(reference, dtype=np.float64)
    (zero, _, zero_hi), (low, low_lo, low_hi), *rest = REFERENCE_BANDS
    masks = {zero: r <= zero_hi, low: (r > low_lo) & (r < low_hi)}
    for name, lo, hi in rest:
        masks[name] = (r >= lo) & (r < hi)
    return masks


def duty_reversals(duty: np.ndarray, deadband: float = 0.0) -> int:
    """Sign changes of the signed duty between supply (> 0) and exhaust (< 0).

    Samples with |duty| <= ``deadband`` are skipped, so +, 0, − counts one reversal and
    +, 0, + none.
    """
    d = np.asarray(duty, dtype=np.float64).ravel()
    signs = np.sign(d[np.abs(d) > deadband])
    return int(np.count_nonzero(signs[1:] != signs[:-1]))


def _mean_or_nan(values: np.ndarray) -> float:
    return float(np.mean(values)) if values.size else math.nan


def trajectory_metrics(
    time_s: np.ndarray,
    reference: np.ndarray,
    position: np.ndarray,
    duty: np.ndarray,
    openings: np.ndarray,
    *,
    windows: tuple[tuple[float, float], ...] = (),
    duty_deadband: float = 0.0,
) -> dict[str, Any]:
    """Every tracking metric of one trajectory, as a flat dict (keys: docs/metrics.md).

    Args:
        time_s: sample times, uniformly spaced and increasing [s]; sample k closes PWM period k.
        reference, position: reference and piston position [fraction of stroke].
        duty: signed duty of each period (> 0 supply, < 0 exhaust) [-1, 1].
        openings: valve openings counted in each period, shape (n,) (both valves) or (n, 2)
            (supply, exhaust).
        windows: (start, stop) time windows [s] for windowed (4.1), e.g.
            :data:`THESIS_WINDOWS_S` on the thesis cycle; NaN for a window the run does not
            reach to its end.
        duty_deadband: |duty| at or below this is "off" when counting reversals.

    Returns:
        Floats (NaN where a metric is undefined: (4.1)/(4.2) of an all-zero reference, the
        error of an empty band, a window outside the run) and integer counts.

    Raises:
        ValueError: arrays of different lengths, fewer than 2 samples, or times not increasing.
    """
    t = np.asarray(time_s, dtype=np.float64).ravel()
    r, y = _pair(reference, position)
    d = np.asarray(duty, dtype=np.float64).ravel()
    ops = np.asarray(openings)
    if not (t.size == r.size == d.size == ops.shape[0]) or ops.ndim not in (1, 2):
        raise ValueError(
            f"time {t.shape}, reference {r.shape}, duty {d.shape} and openings {ops.shape} "
            "must have the same number of samples"
        )
    if t.size < 2 or not np.all(np.diff(t) > 0):
        raise ValueError("time_s must hold at least 2 strictly increasing samples")
    period = float(t[-1] - t[0]) / (t.size - 1)
    duration = period * t.size
    err = np.abs(r - y)
    scale = float(np.max(np.abs(r)))
    out: dict[str, Any] = {"samples": int(t.size), "duration_s": duration, "reference_max": scale}
    out["mean_rel_error_pct"] = 100 * float(np.mean(err)) / scale if scale > 0 else math.nan
    out["max_rel_error_pct"] = 100 * float(np.max(err)) / scale if scale > 0 else math.nan
    out["mean_abs_error_pct"] = 100 * float(np.mean(err))
    out["max_abs_error_pct"] = 100 * float(np.max(err))
    out["rms_error_pct"] = 100 * float(np.sqrt(np.mean(err**2)))
    for lo, hi in windows:
        sl = window_slice(t, lo, hi)
        reached = sl.stop > sl.start and t[-1] >= hi - period * (1 + 1e-9)
        mre = 100 * float(np.mean(err[sl])) / scale if reached and scale > 0 else math.nan
        out[f"mean_rel_error_{lo:g}-{hi:g}s_pct"] = mre
        out[f"mean_abs_error_{lo:g}-{hi:g}s_pct"] = (
            100 * float(np.mean(err[sl])) if reached else math.nan
        )
    for name, mask in band_masks(r).items():
        out[f"band_{name}_time_fraction"] = float(np.mean(mask))
        out[f"band_{name}_mean_abs_error_pct"] = 100 * _mean_or_nan(err[mask])
    if ops.ndim == 2:
        out["openings_supply"] = int(ops[:, 0].sum())
        out["openings_exhaust"] = int(ops[:, 1].sum())
    out["openings_total"] = int(ops.sum())
    out["openings_per_min"] = out["openings_total"] / (duration / 60.0)
    out["duty_reversals"] = duty_reversals(d, duty_deadband)
    out["chatter_per_s"] = out["duty_reversals"] / duration
    low = (y <= END_STOP_TOLERANCE) & (r > END_STOP_MARGIN)
    high = (y >= 1.0 - END_STOP_TOLERANCE) & (r < 1.0 - END_STOP_MARGIN)
    out["end_stop_low_time_fraction"] = float(np.mean(low))
    out["end_stop_high_time_fraction"] = float(np.mean(high))
    out["end_stop_time_fraction"] = float(np.mean(low | high))
    return out


def metrics_of(trajectory: Any, *, windows: tuple[tuple[float, float], ...] = ()) -> dict[str, Any]:
    """:func:`trajectory_metrics` of an :class:`~pneumo_env.evaluation.runner.Trajectory`.

    Sample 0 (the state after reset, before any action) is left out, as in the thesis tables.
    """
    tr = trajectory
    return trajectory_metrics(
        tr.time_s[1:],
        tr.reference[1:],
        tr.position[1:],
        tr.action[1:],
        np.column_stack([tr.supply_openings[1:], tr.exhaust_openings[1:]]),
        windows=windows,
    )
