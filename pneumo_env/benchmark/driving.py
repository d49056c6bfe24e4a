"""The two driving-case families: thesis-like (:class:`ThesisDriving`) and smooth
(:class:`SmoothDriving`).

The thesis evaluates its controllers on a 30-minute reference "measured from a common driving
case" (section 6.5, Figures 6.12-6.15). Its text names the features seen in the zooms of
Figures 6.14/6.15: rapid increases, rapid decreases, moderately alternating stretches,
overshoots after steps, and "lots of time periods with zero as reference"; Table 6.2 picks
two windows "with few static levels". The measured cycle itself is not public.

* :class:`ThesisDriving` is :func:`pneumo_env.references.synthesize_driving_case`, the
  synthetic stand-in the package ships: long zero stretches, near-step moves, alternating
  stretches, static levels. Member ``s`` is ``synthesize_driving_case(seed=s)`` (its own
  ``default_rng(s)``); the shipped ``driving_case.csv`` is member 2007.
* :class:`SmoothDriving` is a second character, written for this benchmark from the same
  description read the other way round: the transitions of a real EGR position demand are
  shaped by the engine's air path and by the ECU's rate limits and filters, so they come as
  ramps of finite slope, S-shaped transitions and first-order approaches rather than steps;
  plateaus carry small 0.1-1 Hz oscillations (boost and EGR-loop ripple) and the EGR valve is
  closed for shorter stretches (about a quarter of the time instead of about a third or more).
  It is not fitted to any measured cycle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pneumo_env.benchmark.segments import Piecewise
from pneumo_env.benchmark.shapes import check_range, log_uniform

THESIS_SAMPLE_PER_S = 10
"""Sample rate of :func:`~pneumo_env.references.synthesize_driving_case` (10 Hz) [1/s]."""
THESIS_MARGIN_S = 2.0
"""Extra length synthesised past the episode [s]: longer than the longest ramp (1.5 s), so the
ramp that the synthesiser cuts at its end never reaches into the episode and a longer episode
extends a shorter one sample for sample."""


@dataclass(frozen=True, slots=True)
class ThesisDriving:
    """The thesis-like synthetic driving case, member ``seed`` = ``synthesize_driving_case(seed)``.

    Synthesised at 10 Hz for the episode plus :data:`THESIS_MARGIN_S`, then linearly
    interpolated to the requested grid, exactly as :class:`~pneumo_env.references.DrivingCase`
    replays the shipped CSV (so member 2007 over 1800 s equals the shipped cycle bit for bit).
    The segment statistics are those of the synthesiser (docs/references.md lists them).
    """

    def member(self, seed: int, family: str, n_steps: int, dt: float) -> np.ndarray:
        """The reference of family member ``seed`` (``family`` is unused: the seed is direct)."""
        from pneumo_env.references import synthesize_driving_case

        duration = (n_steps - 1) * dt + THESIS_MARGIN_S
        _, r = synthesize_driving_case(seed, duration, 1.0 / THESIS_SAMPLE_PER_S)
        t = np.arange(r.size) / THESIS_SAMPLE_PER_S  # parses like the CSV's "%.1f" times
        return np.interp(np.arange(n_steps) * dt, t, r)


@dataclass(frozen=True, slots=True)
class SmoothDriving:
    """A driving case of smooth transitions, oscillating plateaus and shorter closed stretches.

    Starts closed (0) for ``start_zero_s``; then segments follow one another at random with
    probabilities ``kind_weights`` over (closed, ramp, s_curve, first_order, oscillating,
    static). A transition goes to a new level drawn from a Beta(``level_beta``) distribution
    scaled to ``level_range`` (redrawn until it differs by ``min_change``) and is followed by a
    plateau hold; "closed" goes to 0 by a ramp or an S-curve and holds 0; "oscillating" adds
    a sine of small amplitude to the current plateau; "static" holds it.
    """

    start_zero_s: tuple[float, float] = (2.0, 8.0)
    """(low, high) of the closed stretch at the start [s]."""
    kind_weights: tuple[float, float, float, float, float, float] = (
        0.24, 0.22, 0.2, 0.2, 0.14, 0.12,
    )  # fmt: skip
    """Relative probabilities of (closed, ramp, s_curve, first_order, oscillating, static)."""
    closed_hold_s: tuple[float, float] = (6.0, 40.0)
    """(low, high) of a closed (zero) stretch, uniform [s]."""
    level_range: tuple[float, float] = (0.05, 0.95)
    """(low, high) the plateau levels are scaled to [fraction of stroke]."""
    level_beta: tuple[float, float] = (2.0, 2.5)
    """(a, b) of the Beta distribution of plateau levels (mean a/(a+b) of the range)."""
    min_change: float = 0.05
    """Smallest level change of a transition [fraction of stroke]."""
    slope_range_per_s: tuple[float, float] = (0.03, 0.3)
    """(low, high) of a ramp's |slope|, log-uniform [fraction of stroke / s]."""
    s_curve_s: tuple[float, float] = (1.0, 6.0)
    """(low, high) of an S-curve's duration, uniform [s]."""
    tau_range_s: tuple[float, float] = (0.3, 3.0)
    """(low, high) of a first-order approach's time constant, log-uniform [s]."""
    settle_taus: tuple[float, float] = (3.0, 6.0)
    """(low, high) of a first-order approach's length in time constants."""
    plateau_hold_s: tuple[float, float] = (2.0, 15.0)
    """(low, high) of the hold after a transition, uniform [s]."""
    oscillation_amplitude: tuple[float, float] = (0.005, 0.03)
    """(low, high) of a plateau oscillation's amplitude, uniform, at most the distance to
    the nearer stop [fraction of stroke]."""
    oscillation_hz: tuple[float, float] = (0.1, 1.0)
    """(low, high) of a plateau oscillation's frequency, log-uniform [Hz]."""
    oscillation_s: tuple[float, float] = (5.0, 30.0)
    """(low, high) of a plateau oscillation's duration (rounded to whole half periods) [s]."""
    static_hold_s: tuple[float, float] = (3.0, 20.0)
    """(low, high) of a static plateau, uniform [s]."""

    def __post_init__(self) -> None:
        o = "SmoothDriving"
        for name in ("start_zero_s", "closed_hold_s", "s_curve_s", "plateau_hold_s",
                     "oscillation_s", "static_hold_s"):  # fmt: skip
            check_range(o, name, getattr(self, name), 1e-3, math.inf)
        check_range(o, "level_range", self.level_range, 0.0, 1.0)
        check_range(o, "level_beta", (min(self.level_beta),) * 2, 1e-3, math.inf)
        check_range(o, "min_change", (self.min_change,) * 2, 0.0,
                    (self.level_range[1] - self.level_range[0]) / 2)  # fmt: skip
        check_range(o, "slope_range_per_s", self.slope_range_per_s, 1e-6, math.inf)
        check_range(o, "tau_range_s", self.tau_range_s, 1e-3, math.inf)
        check_range(o, "settle_taus", self.settle_taus, 0.1, math.inf)
        check_range(o, "oscillation_amplitude", self.oscillation_amplitude, 0.0, 0.5)
        check_range(o, "oscillation_hz", self.oscillation_hz, 1e-3, math.inf)
        w = self.kind_weights
        if len(w) != 6 or min(w) < 0 or sum(w) <= 0:
            raise ValueError(f"{o}.kind_weights={w!r} must be 6 weights >= 0 with a positive sum")

    def _level(self, rng: np.random.Generator, current: float) -> float:
        lo, hi = self.level_range
        while True:
            level = lo + (hi - lo) * rng.beta(*self.level_beta)
            if abs(level - current) >= self.min_change:
                return float(level)

    def _transition(self, rng: np.random.Generator, path: Piecewise, kind: int) -> None:
        target = self._level(rng, path.level)
        if kind == 1:
            path.ramp_at_slope(target, log_uniform(rng, self.slope_range_per_s))
        elif kind == 2:
            path.s_curve(target, rng.uniform(*self.s_curve_s))
        else:
            tau = log_uniform(rng, self.tau_range_s)
            path.first_order(target, tau, tau * rng.uniform(*self.settle_taus))
        path.hold(rng.uniform(*self.plateau_hold_s))

    def draw(self, rng: np.random.Generator, n_steps: int, dt: float) -> np.ndarray:
        path = Piecewise(0.0)
        path.hold(rng.uniform(*self.start_zero_s))
        p = np.asarray(self.kind_weights, dtype=np.float64)
        p = p / p.sum()
        horizon = n_steps * dt
        while path.end_s < horizon:
            kind = int(rng.choice(6, p=p))
            if path.level == 0.0 and kind in (0, 4, 5):
                kind = 1 + int(rng.integers(3))  # leave the closed state by a transition
            if kind == 0:
                if rng.random() < 0.5:
                    path.ramp_at_slope(0.0, log_uniform(rng, self.slope_range_per_s))
                else:
                    path.s_curve(0.0, rng.uniform(*self.s_curve_s))
                path.hold(rng.uniform(*self.closed_hold_s), 0.0)
            elif kind in (1, 2, 3):
                self._transition(rng, path, kind)
            elif kind == 4:
                room = min(path.level, 1.0 - path.level)
                amplitude = min(rng.uniform(*self.oscillation_amplitude), room)
                f = log_uniform(rng, self.oscillation_hz)
                half_periods = max(1, round(rng.uniform(*self.oscillation_s) * 2.0 * f))
                path.oscillate(amplitude, f, half_periods)
            else:
                path.hold(rng.uniform(*self.static_hold_s))
        return path.sample(n_steps, dt)
