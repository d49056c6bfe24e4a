"""Test-signal shapes of the benchmark: step ladders, slow ramps, sines, chirps, random walks,
holds near the end stops.

Each shape is a frozen dataclass of documented parameters (units and ranges in the field
docstrings) with ``draw(rng, n_steps, dt) -> float64 array in [0, 1]`` that draws only from the
generator it is given. :mod:`pneumo_env.benchmark.families` gives each shape its seeded
generator, its default duration and its train/test seed splits. All levels are fractions of
the stroke.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pneumo_env.benchmark.segments import Piecewise


def check_range(owner: str, name: str, pair: tuple[float, float], lo: float, hi: float) -> None:
    """Raise unless ``lo <= low <= high <= hi`` for ``pair = (low, high)``."""
    a, b = pair
    if not (lo <= a <= b <= hi):
        raise ValueError(f"{owner}.{name}={pair!r} must satisfy {lo} <= low <= high <= {hi}")


def log_uniform(rng: np.random.Generator, pair: tuple[float, float]) -> float:
    """A value whose logarithm is uniform on [log low, log high]."""
    return float(math.exp(rng.uniform(math.log(pair[0]), math.log(pair[1]))))


@dataclass(frozen=True, slots=True)
class StepLadder:
    """Staircases sweeping up and down the stroke.

    A sweep climbs (or descends) in equal rungs of a drawn height, each held for a drawn time,
    and turns back before the next rung would leave ``level_range``; every sweep draws a new
    rung height. The start level is drawn uniformly in ``level_range``. Every step is a jump of
    exactly one rung height.
    """

    level_range: tuple[float, float] = (0.0, 1.0)
    """(low, high) the ladders stay within [fraction of stroke]."""
    rung_range: tuple[float, float] = (0.05, 0.2)
    """(low, high) of the rung height, drawn uniformly per sweep [fraction of stroke]."""
    hold_range_s: tuple[float, float] = (2.0, 6.0)
    """(low, high) of the hold time of each rung, drawn uniformly [s]."""

    def __post_init__(self) -> None:
        check_range("StepLadder", "level_range", self.level_range, 0.0, 1.0)
        check_range("StepLadder", "rung_range", self.rung_range, 1e-3, 1.0)
        check_range("StepLadder", "hold_range_s", self.hold_range_s, 1e-3, math.inf)
        if self.rung_range[1] > (self.level_range[1] - self.level_range[0]) / 2:
            raise ValueError(
                f"StepLadder.rung_range={self.rung_range!r}: the largest rung must not exceed "
                f"half of level_range={self.level_range!r} (so a rung fits from any level)"
            )

    def draw(self, rng: np.random.Generator, n_steps: int, dt: float) -> np.ndarray:
        lo, hi = self.level_range
        path = Piecewise(rng.uniform(lo, hi))
        direction = 1.0 if rng.random() < 0.5 else -1.0
        horizon = n_steps * dt
        while path.end_s < horizon:
            rung = rng.uniform(*self.rung_range)
            if not lo <= path.level + direction * rung <= hi:
                direction = -direction
            while path.end_s < horizon and lo <= path.level + direction * rung <= hi:
                path.hold(rng.uniform(*self.hold_range_s))
                path.step(path.level + direction * rung)
            direction = -direction
        return path.sample(n_steps, dt)


@dataclass(frozen=True, slots=True)
class SlowRamps:
    """Straight ramps of slow, drawn slope between drawn levels, each followed by a hold."""

    level_range: tuple[float, float] = (0.0, 1.0)
    """(low, high) of the corner levels, drawn uniformly [fraction of stroke]."""
    slope_range_per_s: tuple[float, float] = (0.01, 0.1)
    """(low, high) of |slope|, drawn log-uniformly per ramp [fraction of stroke / s]."""
    min_change: float = 0.1
    """Smallest level change of a ramp [fraction of stroke] (levels are redrawn until met)."""
    hold_range_s: tuple[float, float] = (1.0, 5.0)
    """(low, high) of the hold after each ramp, drawn uniformly [s]."""

    def __post_init__(self) -> None:
        check_range("SlowRamps", "level_range", self.level_range, 0.0, 1.0)
        check_range("SlowRamps", "slope_range_per_s", self.slope_range_per_s, 1e-6, math.inf)
        check_range("SlowRamps", "hold_range_s", self.hold_range_s, 1e-3, math.inf)
        span = self.level_range[1] - self.level_range[0]
        check_range("SlowRamps", "min_change", (self.min_change,) * 2, 0.0, span / 2)

    def draw(self, rng: np.random.Generator, n_steps: int, dt: float) -> np.ndarray:
        path = Piecewise(rng.uniform(*self.level_range))
        horizon = n_steps * dt
        while path.end_s < horizon:
            target = rng.uniform(*self.level_range)
            while abs(target - path.level) < self.min_change:
                target = rng.uniform(*self.level_range)
            path.ramp_at_slope(target, log_uniform(rng, self.slope_range_per_s))
            path.hold(rng.uniform(*self.hold_range_s))
        return path.sample(n_steps, dt)


def _offset_and_amplitude(
    rng: np.random.Generator,
    offset_range: tuple[float, float],
    amplitude_range: tuple[float, float],
) -> tuple[float, float]:
    """A mean level and an amplitude that keeps offset ± amplitude inside [0, 1]."""
    offset = rng.uniform(*offset_range)
    amplitude = rng.uniform(*amplitude_range)
    return offset, min(amplitude, offset, 1.0 - offset)


@dataclass(frozen=True, slots=True)
class Sine:
    """offset + amplitude·sin(2π f t + φ), one frequency per episode; never clipped.

    The amplitude is drawn in ``amplitude_range`` and then limited to min(offset, 1 − offset),
    so the sine stays inside [0, 1]; f is log-uniform, φ uniform in [0, 2π).
    """

    offset_range: tuple[float, float] = (0.15, 0.85)
    """(low, high) of the mean level [fraction of stroke]."""
    amplitude_range: tuple[float, float] = (0.02, 0.3)
    """(low, high) of the amplitude before the [0, 1] limit [fraction of stroke]."""
    frequency_range_hz: tuple[float, float] = (0.05, 2.0)
    """(low, high) of the frequency, drawn log-uniformly [Hz]."""

    def __post_init__(self) -> None:
        check_range("Sine", "offset_range", self.offset_range, 0.0, 1.0)
        check_range("Sine", "amplitude_range", self.amplitude_range, 0.0, 0.5)
        check_range("Sine", "frequency_range_hz", self.frequency_range_hz, 1e-6, math.inf)

    def draw(self, rng: np.random.Generator, n_steps: int, dt: float) -> np.ndarray:
        offset, amplitude = _offset_and_amplitude(rng, self.offset_range, self.amplitude_range)
        frequency = log_uniform(rng, self.frequency_range_hz)
        phase = rng.uniform(0.0, 2.0 * math.pi)
        t = np.arange(n_steps) * dt
        return np.clip(offset + amplitude * np.sin(2.0 * math.pi * frequency * t + phase), 0, 1)


@dataclass(frozen=True, slots=True)
class Chirp:
    """offset + amplitude·sin φ(t) whose frequency sweeps exponentially over the whole band.

    f(t) = f_lo·(f_hi/f_lo)^u(t), u a triangle wave between 0 and 1 that takes
    ``sweep_s`` from one end to the other and starts at 0 (up-sweep) or 1 (down-sweep) with
    equal probability; φ(t) = φ0 + 2π·Σ f(t_j)·dt (phase continuous). Offset and amplitude as
    for :class:`Sine`.
    """

    offset_range: tuple[float, float] = (0.15, 0.85)
    """(low, high) of the mean level [fraction of stroke]."""
    amplitude_range: tuple[float, float] = (0.02, 0.3)
    """(low, high) of the amplitude before the [0, 1] limit [fraction of stroke]."""
    frequency_range_hz: tuple[float, float] = (0.05, 2.0)
    """(f_lo, f_hi), the band each sweep covers end to end [Hz]."""
    sweep_s: float = 120.0
    """Duration of one sweep from f_lo to f_hi or back [s]."""

    def __post_init__(self) -> None:
        check_range("Chirp", "offset_range", self.offset_range, 0.0, 1.0)
        check_range("Chirp", "amplitude_range", self.amplitude_range, 0.0, 0.5)
        check_range("Chirp", "frequency_range_hz", self.frequency_range_hz, 1e-6, math.inf)
        check_range("Chirp", "sweep_s", (self.sweep_s,) * 2, 1e-3, math.inf)

    def frequency_hz(self, time_s: np.ndarray, upward: bool) -> np.ndarray:
        """Instantaneous frequency f(t) [Hz] of a chirp that starts upward or downward."""
        u = np.mod(np.asarray(time_s) / self.sweep_s + (0.0 if upward else 1.0), 2.0)
        u = np.where(u > 1.0, 2.0 - u, u)
        f_lo, f_hi = self.frequency_range_hz
        return f_lo * (f_hi / f_lo) ** u

    def draw(self, rng: np.random.Generator, n_steps: int, dt: float) -> np.ndarray:
        offset, amplitude = _offset_and_amplitude(rng, self.offset_range, self.amplitude_range)
        upward = bool(rng.random() < 0.5)
        phase0 = rng.uniform(0.0, 2.0 * math.pi)
        f = self.frequency_hz(np.arange(n_steps) * dt, upward)
        phase = phase0 + 2.0 * math.pi * dt * np.concatenate(([0.0], np.cumsum(f[:-1])))
        return np.clip(offset + amplitude * np.sin(phase), 0.0, 1.0)


@dataclass(frozen=True, slots=True)
class RandomWalk:
    """A Gaussian random walk on knots, reflected into [0, 1], linear between knots.

    Per episode a knot interval and a diffusion are drawn; each knot moves by
    N(0, diffusion²·interval) from the previous one, starting from a uniform level.
    """

    start_range: tuple[float, float] = (0.1, 0.9)
    """(low, high) of the start level [fraction of stroke]."""
    diffusion_range_per_sqrt_s: tuple[float, float] = (0.03, 0.15)
    """(low, high) of the increment std over 1 s, log-uniform [fraction of stroke / √s]."""
    knot_range_s: tuple[float, float] = (0.2, 1.0)
    """(low, high) of the knot interval, uniform [s]."""

    def __post_init__(self) -> None:
        check_range("RandomWalk", "start_range", self.start_range, 0.0, 1.0)
        check_range(
            "RandomWalk", "diffusion_range_per_sqrt_s", self.diffusion_range_per_sqrt_s, 1e-6, 10
        )
        check_range("RandomWalk", "knot_range_s", self.knot_range_s, 1e-3, math.inf)

    def draw(self, rng: np.random.Generator, n_steps: int, dt: float) -> np.ndarray:
        start = rng.uniform(*self.start_range)
        diffusion = log_uniform(rng, self.diffusion_range_per_sqrt_s)
        knot_s = rng.uniform(*self.knot_range_s)
        n_knots = math.ceil(n_steps * dt / knot_s) + 2
        steps = rng.normal(0.0, diffusion * math.sqrt(knot_s), n_knots)
        steps[0] = start
        walk = np.mod(np.cumsum(steps), 2.0)  # reflection: fold onto [0, 2) then mirror
        knots = np.where(walk > 1.0, 2.0 - walk, walk)
        return np.clip(np.interp(np.arange(n_steps) * dt, np.arange(n_knots) * knot_s, knots), 0, 1)


@dataclass(frozen=True, slots=True)
class EndStopHolds:
    """Holds close to the end stops: each level lies in the low or the high band.

    Each hold picks the high band with probability ``high_probability``, a level uniformly in
    that band and a hold time; levels change by steps.
    """

    low_band: tuple[float, float] = (0.01, 0.05)
    """(low, high) of the levels near the retracted stop [fraction of stroke]."""
    high_band: tuple[float, float] = (0.90, 0.98)
    """(low, high) of the levels near the extended stop [fraction of stroke]."""
    hold_range_s: tuple[float, float] = (2.0, 8.0)
    """(low, high) of each hold, uniform [s]."""
    high_probability: float = 0.5
    """Probability that a hold is in the high band."""

    def __post_init__(self) -> None:
        check_range("EndStopHolds", "low_band", self.low_band, 0.0, 1.0)
        check_range("EndStopHolds", "high_band", self.high_band, 0.0, 1.0)
        check_range("EndStopHolds", "hold_range_s", self.hold_range_s, 1e-3, math.inf)
        check_range("EndStopHolds", "high_probability", (self.high_probability,) * 2, 0.0, 1.0)

    def draw(self, rng: np.random.Generator, n_steps: int, dt: float) -> np.ndarray:
        path = Piecewise()
        horizon = n_steps * dt
        while path.end_s < horizon:
            band = self.high_band if rng.random() < self.high_probability else self.low_band
            path.hold(rng.uniform(*self.hold_range_s), rng.uniform(*band))
        return path.sample(n_steps, dt)
