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

Batches: the map is a numba kernel over the rows (:func:`map_output`, :func:`fuzzy_i_batch`);
the exact inference is numpy over the batch (:meth:`FuzzyInference.outputs`): min/max over
an (n, 2001) array, the areas by numpy's row sums and the moments by one BLAS dot product
per row (``np.matmul`` of (1, 2001)·(2001, 1) stacks), exactly the operations a single point
uses, so every row is bit for bit its own single-point result.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from baselines.base import ClassicController, check_field, clip_duty, reset_rows
from baselines.integral import IntegralConfig, integral_update, integral_vector, saturation_sign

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


@njit(cache=True, error_model="numpy")
def _clip01(v):
    """``np.clip(v, 0, 1)`` of one value (a NaN passes through)."""
    if math.isnan(v):
        return v
    return 0.0 if v < 0.0 else (1.0 if v > 1.0 else v)


@njit(cache=True, error_model="numpy")
def _ramp(x, lo, hi):
    """:func:`ramp` of one value, the same arithmetic."""
    return _clip01((x - lo) / (hi - lo))


@njit(cache=True, error_model="numpy")
def _triangle(x, a, b, c):
    """:func:`triangle` of one value, the same arithmetic (the smaller side, NaN first)."""
    left = (x - a) / (b - a)
    right = (c - x) / (c - b)
    if math.isnan(left) or math.isnan(right):
        return math.nan
    return _clip01(left if left < right else right)


@njit(cache=True, error_model="numpy")
def rule_strengths(e, y, mf, out):
    """μ of the six rules' premises (6.4.6) at each point (e[i], y[i]), into ``out`` (n, 6).

    ``mf``: e_zero, e_medium (3), e_big (2), y_big (2) of :class:`FuzzyConfig`.
    """
    for i in range(e.shape[0]):
        pm = _triangle(e[i], mf[1], mf[2], mf[3])
        py = _ramp(y[i], mf[6], mf[7])
        out[i, 0] = _ramp(e[i], mf[4], mf[5])  # 1: e big positive -> u big (supply)
        out[i, 1] = pm  # 2: e medium positive -> u medium
        out[i, 2] = _triangle(e[i], -mf[0], 0.0, mf[0])  # 3: e zero -> u zero
        out[i, 3] = _triangle(-e[i], mf[1], mf[2], mf[3])  # 4: e medium negative (exhaust)
        out[i, 4] = _ramp(-e[i], mf[4], mf[5])  # 5: e big negative -> u big (exhaust)
        out[i, 5] = py if py < pm else pm  # 6: e medium positive and y big -> u big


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
        self._mf = np.array([c.e_zero, *c.e_medium, *c.e_big, *c.y_big], dtype=np.float64)

    def strengths(self, e: np.ndarray | float, y: np.ndarray | float) -> np.ndarray:
        """μ of each rule's premise at (e, y): shape (6,) for scalars, (n, 6) for n points."""
        e_arr = np.asarray(e, dtype=np.float64)
        out = np.empty((e_arr.size, 6))
        rule_strengths(
            e_arr.reshape(-1), np.asarray(y, dtype=np.float64).reshape(-1), self._mf, out
        )
        return out.reshape(*e_arr.shape, 6)

    def outputs(self, e: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Signed duty in [−1, 1] by (6.10), (6.16) and (6.14) at n points (float64 (n,))."""
        e = np.asarray(e, dtype=np.float64).reshape(-1)
        y = np.asarray(y, dtype=np.float64).reshape(-1)
        w = self.strengths(e, y)
        # (6.10) min implication, (6.13)/(6.16) max aggregation over the six rules
        nu = np.minimum(w[:, 0:1], self.output_sets[0])
        for k in range(1, w.shape[1]):
            np.maximum(nu, np.minimum(w[:, k : k + 1], self.output_sets[k]), out=nu)
        # (6.14) centre of gravity on the 0.1 % grid of the output universe
        area = nu.sum(axis=1)
        moment = np.matmul(nu[:, None, :], self.u[:, None])[:, 0, 0]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = moment / area / 100.0
        u = np.where(area <= 0.0, 0.0, u)
        return np.where(np.abs(u) < 1e-9, 0.0, u)  # symmetric sets: exact zero, not round-off

    def output(self, e: float, y: float) -> float:
        """Signed duty in [−1, 1] by (6.10), (6.16) and (6.14) at one point."""
        return float(self.outputs(np.array([e]), np.array([y]))[0])

    def table(self, errors: np.ndarray, positions: np.ndarray) -> np.ndarray:
        """Output on a grid, shape (len(errors), len(positions)) (Figure 6.10)."""
        errors = np.asarray(errors, dtype=np.float64)
        positions = np.asarray(positions, dtype=np.float64)
        ee, yy = np.meshgrid(errors, positions, indexing="ij")
        return self.outputs(ee.ravel(), yy.ravel()).reshape(len(errors), len(positions))


@njit(cache=True, error_model="numpy")
def map_output(e, y, errors, positions, values):
    """Bilinear interpolation in the map (6.4.8); inputs clipped to the map's range.

    Raises:
        ValueError: e or y is NaN.
    """
    if errors[0] > e:
        e = errors[0]
    if errors[-1] < e:
        e = errors[-1]
    if positions[0] > y:
        y = positions[0]
    if positions[-1] < y:
        y = positions[-1]
    step_e = errors[1] - errors[0]
    step_y = positions[1] - positions[0]
    qe = (e - errors[0]) / step_e
    qy = (y - positions[0]) / step_y
    if math.isnan(qe) or math.isnan(qy):
        raise ValueError("the fuzzy map cannot be evaluated at a NaN error or position")
    i = min(int(qe), errors.shape[0] - 2)  # the cell
    j = min(int(qy), positions.shape[0] - 2)
    a = (e - errors[i]) / step_e  # where in the cell
    b = (y - positions[j]) / step_y
    v = values
    return (
        (1 - a) * (1 - b) * v[i, j]
        + a * (1 - b) * v[i + 1, j]
        + (1 - a) * b * v[i, j + 1]
        + a * b * v[i + 1, j + 1]
    )


class FuzzyMap:
    """The ECU's interpolated map of the fuzzy output (6.4.8)."""

    def __init__(self, inference: FuzzyInference, n_errors: int, n_positions: int) -> None:
        r = inference.config.e_range
        self.errors = np.linspace(-r, r, n_errors)
        self.positions = np.linspace(0.0, 1.0, n_positions)
        self.values = inference.table(self.errors, self.positions)

    def output(self, e: float, y: float) -> float:
        """Bilinear interpolation; inputs clipped to the map's range."""
        return float(map_output(float(e), float(y), self.errors, self.positions, self.values))


INTEGRAL, PREVIOUS_U = range(2)
"""Columns of the fuzzy-I controller's per-row state."""


@njit(cache=True, error_model="numpy")
def fuzzy_i_batch(obs, error_index, position_index, sample_time_s, use_map, exact, errors,
                  positions, values, ic, state, starts, initial, out):  # fmt: skip
    """u = fuzzy part + I-part (6.4.7, Figure 6.5) for every row; ``state`` (n, 2) updated,
    clipped duties in ``out``. The fuzzy part is the map (``errors``, ``positions``,
    ``values``) if ``use_map``, else ``exact`` (the exact inference of each row)."""
    reset_rows(state, starts, initial)
    for r in range(obs.shape[0]):
        s = state[r]
        e = np.float64(obs[r, error_index])
        y = np.float64(obs[r, position_index])
        f = map_output(e, y, errors, positions, values) if use_map else exact[r]
        total, i_part = integral_update(
            s[INTEGRAL], e, saturation_sign(s[PREVIOUS_U]), sample_time_s, ic
        )
        s[INTEGRAL] = total
        u = f + i_part
        s[PREVIOUS_U] = u
        out[r, 0] = clip_duty(u)


class FuzzyIController(ClassicController):
    """Fuzzy-I controller (6.4, Figure 6.5) as an SB3-style policy."""

    name = "fuzzy_i"
    state_columns = ("integral", "previous_u")

    def __init__(self, config: FuzzyConfig | None = None) -> None:
        super().__init__(config or FuzzyConfig())
        self.inference = FuzzyInference(self.config)
        c = self.config
        self.map = FuzzyMap(self.inference, c.map_errors, c.map_positions) if c.map_errors else None
        self._ic = integral_vector(c.integral)
        self._no_exact = np.empty(0)
        # a 2×2 stand-in keeps the kernel's argument types when there is no map
        grid = np.array([0.0, 1.0])
        self._map_arrays = (
            (self.map.errors, self.map.positions, self.map.values)
            if self.map is not None
            else (grid, grid, np.zeros((2, 2)))
        )

    def fuzzy_output(self, e: float, y: float) -> float:
        """The fuzzy part alone: map if configured, else exact inference."""
        if self.map is not None:
            return self.map.output(e, y)
        r = self.config.e_range
        return self.inference.output(min(max(e, -r), r), y)

    def _exact_outputs(self, obs: np.ndarray) -> np.ndarray:
        """The exact inference of every row, e clipped to ±e_range (empty with a map)."""
        if self.map is not None:
            return self._no_exact
        r = self.config.e_range
        e = obs[:, self.layout.error].astype(np.float64)
        e = np.where(-r > e, -r, e)  # max(e, −r)
        e = np.where(r < e, r, e)  # min(·, r)
        return self.inference.outputs(e, obs[:, self.layout.position])

    def _act_batch(
        self, obs: np.ndarray, state: np.ndarray, starts: np.ndarray, out: np.ndarray
    ) -> None:
        fuzzy_i_batch(
            obs, self.layout.error, self.layout.position, self.sample_time_s,
            self.map is not None, self._exact_outputs(obs),
            *self._map_arrays, self._ic, state, starts, self._initial, out,
        )  # fmt: skip
