"""Tracking metrics: thesis (4.1), (4.2), RMS, openings and step-response figures.

Positions and references are in fractions of the stroke, sampled once per PWM period.
"""

from __future__ import annotations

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
