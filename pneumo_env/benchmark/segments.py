"""A continuous-time reference built segment by segment, then sampled on the PWM grid.

The families of :mod:`pneumo_env.benchmark.shapes` describe a reference as a chain of
segments in continuous time (holds, ramps, S-curves, first-order approaches, oscillations),
each starting at the level where the previous one ended, so the reference is continuous
except at deliberate steps. A segment never depends on the episode length: drawing more
segments for a longer episode leaves the earlier ones, and so the earlier samples, unchanged.
"""

from __future__ import annotations

import math

import numpy as np

_HOLD, _RAMP, _S_CURVE, _FIRST_ORDER, _OSCILLATE = range(5)


class Piecewise:
    """Segments in continuous time from t = 0; :meth:`sample` evaluates them on a grid.

    Levels are fractions of the stroke, times in seconds. ``level`` is the value at the
    current end of the chain (``end_s``).
    """

    __slots__ = ("_segments", "end_s", "level")

    def __init__(self, level: float = 0.0) -> None:
        self.level = float(level)
        self.end_s = 0.0
        self._segments: list[tuple[int, float, float, float, float, float]] = []

    def _add(self, kind: int, seconds: float, a: float, b: float, c: float, end: float) -> None:
        if not seconds > 0.0:
            raise ValueError(f"segment duration {seconds!r} s must be > 0")
        self._segments.append((kind, self.end_s, seconds, a, b, c))
        self.end_s += seconds
        self.level = end

    def step(self, level: float) -> None:
        """Jump to ``level`` now (the next segment starts there)."""
        self.level = float(level)

    def hold(self, seconds: float, level: float | None = None) -> None:
        """Hold ``level`` (default: the current level) for ``seconds``."""
        value = self.level if level is None else float(level)
        self._add(_HOLD, seconds, value, 0.0, 0.0, value)

    def ramp(self, target: float, seconds: float) -> None:
        """Straight line from the current level to ``target`` in ``seconds``."""
        self._add(_RAMP, seconds, self.level, target, 0.0, target)

    def ramp_at_slope(self, target: float, slope_per_s: float) -> None:
        """Straight line to ``target`` at ``slope_per_s`` [stroke/s] (no-op if already there)."""
        if target != self.level:
            self.ramp(target, abs(target - self.level) / slope_per_s)

    def s_curve(self, target: float, seconds: float) -> None:
        """Raised cosine l0 + (target − l0)·(1 − cos(π τ/T))/2, zero slope at both ends."""
        self._add(_S_CURVE, seconds, self.level, target, 0.0, target)

    def first_order(self, target: float, tau_s: float, seconds: float) -> None:
        """Exponential approach l0 + (target − l0)·(1 − exp(−τ/τ_s)) for ``seconds``."""
        end = target + (self.level - target) * math.exp(-seconds / tau_s)
        self._add(_FIRST_ORDER, seconds, self.level, target, tau_s, end)

    def oscillate(self, amplitude: float, frequency_hz: float, half_periods: int) -> None:
        """level + amplitude·sin(2π f τ) for a whole number of half periods (ends at level)."""
        seconds = half_periods / (2.0 * frequency_hz)
        self._add(_OSCILLATE, seconds, self.level, amplitude, frequency_hz, self.level)

    def sample(self, n_steps: int, dt: float) -> np.ndarray:
        """Values at t = k·dt, k = 0 … n_steps − 1, clipped to [0, 1] against rounding.

        Times past the last segment hold the final level.
        """
        t = np.arange(n_steps) * dt
        out = np.full(n_steps, self.level)
        for kind, t0, seconds, a, b, c in self._segments:
            lo, hi = np.searchsorted(t, (t0, t0 + seconds), "left")
            if hi <= lo:
                continue
            tau = t[lo:hi] - t0
            if kind == _HOLD:
                out[lo:hi] = a
            elif kind == _RAMP:
                out[lo:hi] = a + (b - a) * (tau / seconds)
            elif kind == _S_CURVE:
                out[lo:hi] = a + (b - a) * 0.5 * (1.0 - np.cos(math.pi * tau / seconds))
            elif kind == _FIRST_ORDER:
                out[lo:hi] = b + (a - b) * np.exp(-tau / c)
            else:
                out[lo:hi] = a + b * np.sin(2.0 * math.pi * c * tau)
        return np.clip(out, 0.0, 1.0)
