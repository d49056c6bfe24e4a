"""The classic controllers and the oracle as they were before batching (commit 64b1dec): one
Python call per row and PWM period, a memory object per row, every candidate of the oracle
simulated over the whole horizon with ``step_period``.

Private reference for the tests: the batched controllers must give exactly these actions
(``test_batched.py``, ``test_oracle.py``); ``data/reference_actions.npz``, recorded from the
code of that commit, pins this copy. Only the public config dataclasses and the plant kernel
are shared with the package.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from baselines.fuzzy import FuzzyConfig
from baselines.integral import IntegralConfig
from baselines.oracle import OracleConfig
from baselines.p_feedforward import PFeedforwardConfig
from baselines.pid import PIDConfig
from pneumo_env.envs.observation import ObservationLayout
from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import N_TRACE_COLS, step_period

OUTPUT_POINTS = 2001


def clip_duty(u: float) -> float:
    return -1.0 if u < -1.0 else (1.0 if u > 1.0 else u)


def saturation_sign(u: float) -> int:
    return 1 if u >= 1.0 else (-1 if u <= -1.0 else 0)


def evaluate_curve(coefficients: tuple[float, ...], position: float) -> float:
    value = 0.0
    for c in reversed(coefficients):
        value = value * position + c
    return value


class IntegralPart:
    def __init__(self, config: IntegralConfig) -> None:
        self.config = config
        self.total = 0.0

    def update(self, error: float, saturated_sign: int, sample_time_s: float) -> float:
        c = self.config
        mag = abs(error)
        if mag <= c.tolerance or mag > c.outer_limit:
            self.total = 0.0
            return 0.0
        if (self.total > 0.0 and error < 0.0) or (self.total < 0.0 and error > 0.0):
            self.total = 0.0
        direction = 1 if error > 0.0 else -1
        if saturated_sign != direction:
            self.total += error * sample_time_s
        gain = c.gain_supply if self.total > 0.0 else c.gain_exhaust
        return gain * self.total


class RowController:
    """The old ``ClassicController.predict``: a Python loop over the rows."""

    env_kwargs: dict[str, Any] = {}

    def __init__(self, config: Any, layout: ObservationLayout, sample_time_s: float) -> None:
        self.config = config
        self.layout = layout
        self.sample_time_s = sample_time_s
        self._memory: list[Any] = []

    def _new_memory(self) -> Any:
        return None

    def _act(self, obs: np.ndarray, memory: Any) -> float:
        raise NotImplementedError

    def reset(self) -> None:
        self._memory = []

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.asarray(observation, dtype=np.float64)
        single = obs.ndim == 1
        batch = obs.reshape(1, -1) if single else obs
        n = batch.shape[0]
        if len(self._memory) != n:
            self._memory = [self._new_memory() for _ in range(n)]
        if episode_start is not None:
            for i, start in enumerate(np.asarray(episode_start, dtype=bool).reshape(-1)):
                if start:
                    self._memory[i] = self._new_memory()
        out = np.empty((n, 1), dtype=np.float32)
        for i in range(n):
            out[i, 0] = clip_duty(self._act(batch[i], self._memory[i]))
        return (out[0] if single else out), state


class _PIDMemory:
    def __init__(self, config: IntegralConfig) -> None:
        self.integral = IntegralPart(config)
        self.previous_error: float | None = None
        self.previous_u = 0.0


class RowPID(RowController):
    def _new_memory(self) -> Any:
        return _PIDMemory(self.config.integral)

    def _act(self, obs: np.ndarray, memory: Any) -> float:
        c: PIDConfig = self.config
        e = float(obs[self.layout.error])
        de = 0.0 if memory.previous_error is None else e - memory.previous_error
        memory.previous_error = e
        t_s = self.sample_time_s
        i_part = memory.integral.update(e, saturation_sign(memory.previous_u), t_s)
        if abs(e) <= c.deadband:
            u = 0.0
        elif e > 0.0:
            u = c.gain_supply * (e + c.derivative_time_supply_s * de / t_s) + i_part
            u = max(u, 0.0)
        else:
            u = c.gain_exhaust * (e + c.derivative_time_exhaust_s * de / t_s) + i_part
            u = min(u, 0.0)
        memory.previous_u = u
        return u


def ramp(x, lo, hi):
    return np.clip((np.asarray(x, dtype=np.float64) - lo) / (hi - lo), 0.0, 1.0)


def triangle(x, a, b, c):
    x = np.asarray(x, dtype=np.float64)
    return np.clip(np.minimum((x - a) / (b - a), (c - x) / (c - b)), 0.0, 1.0)


class RowInference:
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
        self.output_sets = np.stack([pb, pm, z, nm, nb, pb])

    def strengths(self, e: float, y: float) -> np.ndarray:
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
        w = self.strengths(e, y)
        nu = np.max(np.minimum(w[:, None], self.output_sets), axis=0)
        area = float(nu.sum())
        if area <= 0.0:
            return 0.0
        u = float(np.dot(self.u, nu) / area) / 100.0
        return 0.0 if abs(u) < 1e-9 else u

    def table(self, errors: np.ndarray, positions: np.ndarray) -> np.ndarray:
        return np.array([[self.output(float(e), float(y)) for y in positions] for e in errors])


class RowMap:
    def __init__(self, inference: RowInference, n_errors: int, n_positions: int) -> None:
        r = inference.config.e_range
        self.errors = np.linspace(-r, r, n_errors)
        self.positions = np.linspace(0.0, 1.0, n_positions)
        self.values = inference.table(self.errors, self.positions)

    def output(self, e: float, y: float) -> float:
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


class _FuzzyMemory:
    def __init__(self, config: IntegralConfig) -> None:
        self.integral = IntegralPart(config)
        self.previous_u = 0.0


class RowFuzzyI(RowController):
    def __init__(self, config: FuzzyConfig, layout: ObservationLayout, sample_time_s: float):
        super().__init__(config, layout, sample_time_s)
        self.inference = RowInference(config)
        c = config
        self.map = RowMap(self.inference, c.map_errors, c.map_positions) if c.map_errors else None

    def _new_memory(self) -> Any:
        return _FuzzyMemory(self.config.integral)

    def fuzzy_output(self, e: float, y: float) -> float:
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


class RowPFeedforward(RowController):
    def _gain(self, supply: bool, y: float) -> float:
        return self.config.gain_supply if supply else self.config.gain_exhaust

    def _feedforward(self, supply: bool, y: float, obs: np.ndarray) -> float:
        c: PFeedforwardConfig = self.config
        curve = c.supply_feedforward if supply else c.exhaust_feedforward
        return c.feedforward_scale * evaluate_curve(curve, y)

    def _act(self, obs: np.ndarray, memory: Any) -> float:
        e, y = float(obs[self.layout.error]), float(obs[self.layout.position])
        if abs(e) <= self.config.deadband:
            return 0.0
        supply = e > 0.0
        ff = self._feedforward(supply, y, obs)
        u = self._gain(supply, y) * e
        return ff + u if supply else -ff + u


class RowGainScheduled(RowPFeedforward):
    def _gain(self, supply: bool, y: float) -> float:
        c = self.config
        k, a = (
            (c.gain_supply, c.gain_slope_supply)
            if supply
            else (c.gain_exhaust, c.gain_slope_exhaust)
        )
        return max(0.0, k * (1.0 + a * (y - 0.5)))


class RowResistanceFeedforward(RowGainScheduled):
    def _feedforward(self, supply: bool, y: float, obs: np.ndarray) -> float:
        ff = super()._feedforward(supply, y, obs)
        r = self.layout.coil_resistance
        if r.stop - r.start != 2 or obs.shape[0] < self.layout.size:
            raise ValueError("needs the coil-resistance observation")
        c = self.config
        if supply:
            return ff + c.resistance_slope_supply * (float(obs[r.start]) - 1.0)
        return ff + c.resistance_slope_exhaust * (float(obs[r.start + 1]) - 1.0)


ROW_CONTROLLERS = {
    "pid": RowPID,
    "fuzzy_i": RowFuzzyI,
    "p_feedforward": RowPFeedforward,
    "gain_scheduled": RowGainScheduled,
    "resistance_feedforward": RowResistanceFeedforward,
}


def lookahead_costs(y0, p, reference_m, candidates, hold, horizon, opening_weight, out,
                    rate_m=0.0):  # fmt: skip
    """The old oracle kernel's loop (there under numba, here in Python: the same arithmetic);
    ``rate_m`` != 0: the reference at the end of period k is r + k·rate_m, clipped to the
    stroke (``reference_model="ramp"``)."""
    counts = np.zeros(2, dtype=np.int64)
    trace = np.empty((0, N_TRACE_COLS))
    ntrace = np.zeros(1, dtype=np.int64)
    stroke = p[L.PC_X_CYL_MAX]
    for c in range(candidates.shape[0]):
        y = y0.copy()
        u = candidates[c]
        counts[:] = 0
        cost = 0.0
        for k in range(horizon):
            ds, de = 0.0, 0.0
            if k < hold:
                ds, de = max(u, 0.0), max(-u, 0.0)
            if step_period(y, p, ds, de, counts, trace, ntrace) < 0:
                cost = 1e300
                break
            r = min(max(reference_m + (k + 1) * rate_m, 0.0), stroke)
            cost += abs(r - y[L.X_CYL]) / stroke
        out[c] = cost + opening_weight * (counts[0] + counts[1])


def sorted_candidates(config: OracleConfig) -> np.ndarray:
    """The old oracle's candidate order: by |u|, stable."""
    order = np.argsort(np.abs(np.array(config.candidates)), kind="stable")
    return np.array(config.candidates, dtype=np.float64)[order]


def oracle_duty(config: OracleConfig, state: np.ndarray, p: np.ndarray, reference: float) -> float:
    """The old oracle's duty for one row (reference in fractions of stroke, from the obs)."""
    cands = sorted_candidates(config)
    costs = np.empty(len(cands))
    ref_m = float(reference) * p[L.PC_X_CYL_MAX]
    lookahead_costs(
        state, p, ref_m, cands, config.hold_periods, config.horizon, config.opening_weight, costs
    )
    return float(np.float32(clip_duty(float(cands[int(np.argmin(costs))]))))
