"""Fuzzy-I controller of thesis 6.4: six rules (6.4.6), min implication (6.10), max
aggregation (6.13), centre of gravity (6.14), plus the I-part of the PID (6.4.7).

Membership functions (inputs: error e and measured position y in fractions of stroke;
output u in % duty, signed as (6.1)-(6.2)). Figures 6.8-6.9 are not reproduced in the
text, so the breakpoints below are ours, chosen in the ranges of (6.6)-(6.7) and tuned
on the nominal plant (``baselines/configs/fuzzy_i.yaml``):

* ``ePB``: 0 below ``e_big[0]``, linear to 1 at ``e_big[1]`` and above; (6.6) is (0.02, 0.06).
* ``ePM``: triangle ``e_medium`` (left foot, peak, right foot).
* ``eZ``: triangle (−``e_zero``, 0, ``e_zero``).
* ``eNM``, ``eNB``: mirror images of ``ePM``, ``ePB``.
* ``yP`` ("position is big"): 0 below ``y_big[0]``, linear to 1 at ``y_big[1]``.
* ``uPB``: 0 below ``u_big[0]``, linear to 1 at ``u_big[1]`` and 1 up to 100 %; (6.7) is (10, 80).
* ``uPM``: triangle ``u_medium``; ``uZ``: triangle (−``u_zero``, 0, ``u_zero``).
* ``uNM``, ``uNB``: the positive sets mirrored and scaled by ``exhaust_output_scale``
  (the exhaust valve needs a larger duty than the supply valve, 6.3.4).

Rule 6 is implemented as the text states it, "if the error is medium and positive *and* the
position is big": ν6 = min(μ_ePM(e), μ_yP(y), μ_uPB(u)). The printed formula omits μ_ePM,
which would pulse the supply valve at zero error whenever y is large.

The ECU evaluates a map (6.4.8): the exact output tabulated on a grid of ``map_errors`` ×
``map_positions`` points over e ∈ [−e_range, e_range], y ∈ [0, 1], bilinearly interpolated.
``map_errors = 0`` selects the exact inference.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from baselines.base import ClassicController, check_field
from baselines.integral import IntegralConfig, IntegralPart
from baselines.pid import saturation_sign

OUTPUT_POINTS = 2001
"""Quadrature points of the output universe [−100, 100] % for (6.14) (0.1 % spacing)."""


def ramp(x: np.ndarray | float, lo: float, hi: float) -> np.ndarray:
    """0 below ``lo``, 1 above ``hi``, linear between."""
    return np.clip((np.asarray(x, dtype=np.float64) - lo) / (hi - lo), 0.0, 1.0)


def triangle(x: np.ndarray | float, a: float, b: float, c: float) -> np.ndarray:
    """Triangle with feet ``a``, ``c`` and peak ``b``."""
    x = np.asarray(x, dtype=np.float64)
    return np.clip(np.minimum((x - a) / (b - a), (c - x) / (c - b)), 0.0, 1.0)


@dataclass(frozen=True, slots=True)
class FuzzyConfig:
    """Breakpoints of the membership functions, map resolution and I-part."""

    e_zero: float = 0.01
    """Half width of the triangle ``eZ`` [fraction of stroke]."""
    e_medium: tuple[float, float, float] = (0.005, 0.02, 0.05)
    """Feet and peak of ``ePM`` [fraction of stroke]."""
    e_big: tuple[float, float] = (0.02, 0.06)
    """Foot and shoulder of ``ePB`` [fraction of stroke] (6.6)."""
    y_big: tuple[float, float] = (0.3, 1.0)
    """Foot and shoulder of ``yP`` [fraction of stroke]."""
    u_zero: float = 10.0
    """Half width of ``uZ`` [% duty]."""
    u_medium: tuple[float, float, float] = (15.0, 25.0, 35.0)
    """Feet and peak of ``uPM`` [% duty]."""
    u_big: tuple[float, float] = (10.0, 80.0)
    """Foot and shoulder of ``uPB`` [% duty] (6.7)."""
    exhaust_output_scale: float = 1.2
    """Factor on the negative output sets ``uNM``, ``uNB`` [-]."""
    e_range: float = 0.06
    """Error range of the map [fraction of stroke]; outside it e is clipped."""
    map_errors: int = 25
    """Map points along e (0: exact inference)."""
    map_positions: int = 11
    """Map points along y."""
    integral: IntegralConfig = field(default_factory=IntegralConfig)
    """The I-part, as the PID's (6.4.7)."""

    def __post_init__(self) -> None:
        o = "FuzzyConfig"
        check_field(o, "e_zero", self.e_zero, 1e-6, 1.0)
        for name in ("e_medium", "e_big", "y_big", "u_medium", "u_big"):
            v = getattr(self, name)
            if (
                not all(isinstance(a, (int, float)) for a in v)
                or list(v) != sorted(v)
                or len(set(v)) != len(v)
            ):
                raise ValueError(f"{o}.{name}={v!r} must be strictly increasing numbers")
        check_field(o, "u_zero", self.u_zero, 1e-6, 100.0)
        check_field(o, "u_big[1]", self.u_big[1], 0.0, 100.0)
        check_field(o, "u_medium[2]", self.u_medium[2], 0.0, 100.0)
        check_field(
            o, "exhaust_output_scale", self.exhaust_output_scale, 0.1, 100.0 / self.u_big[1]
        )
        check_field(o, "e_range", self.e_range, 1e-3, 1.25)
        if self.e_range <= self.e_big[0]:
            raise ValueError(
                f"{o}.e_range={self.e_range!r} must exceed e_big[0]={self.e_big[0]!r}: "
                "the map clips e to ±e_range, so ePB/eNB could never fire"
            )
        if self.map_errors != 0:
            check_field(o, "map_errors", self.map_errors, 2, 100_000)
        check_field(o, "map_positions", self.map_positions, 2, 100_000)


class FuzzyInference:
    """The exact inference: rule strengths, ν(u) of (6.16) and the centre of gravity (6.14)."""

    def __init__(self, config: FuzzyConfig) -> None:
        c = config
        self.config = c
        self.u = np.linspace(-100.0, 100.0, OUTPUT_POINTS)
        s = c.exhaust_output_scale
        pb = ramp(self.u, *c.u_big)
        pm = triangle(self.u, *c.u_medium)
        nb = ramp(-self.u / s, *c.u_big)
        nm = triangle(-self.u / s, *c.u_medium)
        z = triangle(self.u, -c.u_zero, 0.0, c.u_zero)
        # rows: ν1 … ν6 output sets (rule 6 also concludes uPB)
        self.output_sets = np.stack([pb, pm, z, nm, nb, pb])

    def strengths(self, e: float, y: float) -> np.ndarray:
        """μ of each rule's premise at (e, y)."""
        c = self.config
        pm = float(triangle(e, *c.e_medium))
        return np.array([
            float(ramp(e, *c.e_big)),
            pm,
            float(triangle(e, -c.e_zero, 0.0, c.e_zero)),
            float(triangle(-e, *c.e_medium)),
            float(ramp(-e, *c.e_big)),
            min(pm, float(ramp(y, *c.y_big))),
        ])  # fmt: skip

    def output(self, e: float, y: float) -> float:
        """Signed duty in [−1, 1] by (6.10), (6.16) and (6.14)."""
        w = self.strengths(e, y)
        nu = np.max(np.minimum(w[:, None], self.output_sets), axis=0)
        area = float(nu.sum())
        if area <= 0.0:
            return 0.0
        u = float(np.dot(self.u, nu) / area) / 100.0
        return 0.0 if abs(u) < 1e-9 else u  # symmetric sets: exact zero, not round-off

    def table(self, errors: np.ndarray, positions: np.ndarray) -> np.ndarray:
        """Output on a grid, shape (len(errors), len(positions)) (Figure 6.10)."""
        return np.array([[self.output(float(e), float(y)) for y in positions] for e in errors])


class FuzzyMap:
    """The ECU's interpolated map of the fuzzy output (6.4.8)."""

    def __init__(self, inference: FuzzyInference, n_errors: int, n_positions: int) -> None:
        r = inference.config.e_range
        self.errors = np.linspace(-r, r, n_errors)
        self.positions = np.linspace(0.0, 1.0, n_positions)
        self.values = inference.table(self.errors, self.positions)

    def output(self, e: float, y: float) -> float:
        """Bilinear interpolation; inputs clipped to the map's range."""
        ge, gy = self.errors, self.positions
        e = min(max(e, ge[0]), ge[-1])
        y = min(max(y, gy[0]), gy[-1])
        i = min(int((e - ge[0]) / (ge[1] - ge[0])), len(ge) - 2)
        j = min(int((y - gy[0]) / (gy[1] - gy[0])), len(gy) - 2)
        a = (e - ge[i]) / (ge[1] - ge[0])
        b = (y - gy[j]) / (gy[1] - gy[0])
        v = self.values
        return float(
            (1 - a) * (1 - b) * v[i, j]
            + a * (1 - b) * v[i + 1, j]
            + (1 - a) * b * v[i, j + 1]
            + a * b * v[i + 1, j + 1]
        )


class _Memory:
    __slots__ = ("integral", "previous_u")

    def __init__(self, config: IntegralConfig) -> None:
        self.integral = IntegralPart(config)
        self.previous_u = 0.0


class FuzzyIController(ClassicController):
    """Fuzzy-I controller (6.4, Figure 6.5) as an SB3-style policy."""

    name = "fuzzy_i"

    def __init__(self, config: FuzzyConfig | None = None) -> None:
        super().__init__(config or FuzzyConfig())
        self.inference = FuzzyInference(self.config)
        c = self.config
        self.map = FuzzyMap(self.inference, c.map_errors, c.map_positions) if c.map_errors else None

    def _new_memory(self) -> Any:
        return _Memory(self.config.integral)

    def fuzzy_output(self, e: float, y: float) -> float:
        """The fuzzy part alone: map if configured, else exact inference."""
        if self.map is not None:
            return self.map.output(e, y)
        r = self.config.e_range
        return self.inference.output(min(max(e, -r), r), y)

    def _act(self, obs: np.ndarray, memory: Any) -> float:
        e, y = float(obs[self.layout.error]), float(obs[self.layout.position])
        u = self.fuzzy_output(e, y) + memory.integral.update(
            e, saturation_sign(memory.previous_u), self.sample_time_s
        )
        memory.previous_u = u
        return u
