"""Synthetic bench logs from the plant: the experiments of thesis 3.3 and 4.2, with sensor noise.

Two input designs, both seeded and both starting with a preamble that holds the exhaust
valve open so the initial state (x = 0, P = P_atm) is known exactly:

* ``"steps"`` (3.3, calibration): bursts of 1-3 pulses on one valve at a random duty
  (25-100 %), each followed by 10-30 periods with both valves shut, so the piston rests on
  a static level; the valve moves the piston towards a random target level (kept until
  reached), so the steps cover the whole stroke and pressure range.
* ``"random"`` (4.2, validation): ``rand`` 0-100 % on both valves period by period
  (dynamic stretches), on one valve only, and holds with both shut (static levels).

Noise: Gaussian plus quantisation on position (and pressure); currents are optional.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from pneumo_env.calibration import parameters as fp
from pneumo_env.calibration.logs import BenchLog, write_log
from pneumo_env.calibration.simulation import simulate_log
from pneumo_env.files import atomic_write
from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.plant import rest_state

KINDS = ("steps", "random")


@dataclass(frozen=True)
class SensorNoise:
    """Bench sensor model: y = quantise(x + N(0, σ²))."""

    position_std_m: float = 50e-6
    """σ of the position sensor [m] (0.17 % of a 30 mm stroke)."""
    position_quantum_m: float = 30e-3 / 1024
    """Position resolution [m]: a 10-bit converter over the 30 mm stroke."""
    pressure_std_pa: float = 2e3
    """σ of the pressure sensor [Pa]."""
    pressure_quantum_pa: float = 1e3
    """Pressure resolution [Pa]."""


def _quantise(v: np.ndarray, q: float) -> np.ndarray:
    return np.round(v / q) * q if q > 0 else v


def _target(rng: np.random.Generator, x: float, stroke: float, memo: dict) -> float:
    """A random target level, kept until the piston reaches or crosses it."""
    t = memo.get("target")
    if t is None or abs(x - t) < 0.03 * stroke or (x > t) != memo.get("above", x > t):
        t = memo["target"] = rng.uniform(0.0, stroke)
    memo["above"] = x > t
    return t


def _blocks_steps(rng: np.random.Generator, x: float, stroke: float, memo: dict) -> np.ndarray:
    valve = 0 if x < _target(rng, x, stroke, memo) else 1
    pulses, hold = int(rng.integers(1, 4)), int(rng.integers(10, 31))
    d = np.zeros((pulses + hold, 2))
    d[:pulses, valve] = rng.uniform(0.25, 1.0)
    return d


def _blocks_random(rng: np.random.Generator, x: float, stroke: float, memo: dict) -> np.ndarray:
    kind = rng.choice(3, p=(0.3, 0.4, 0.3))
    if kind == 0:  # static level
        return np.zeros((int(rng.integers(10, 41)), 2))
    n = int(rng.integers(3, 16))
    d = rng.uniform(0.0, 1.0, size=(n, 2))  # MATLAB rand 0-100 %
    if kind == 1:  # one valve, towards a random target
        d[:, 1 if x < _target(rng, x, stroke, memo) else 0] = 0.0
    return d


def generate_log(
    params: PlantParams,
    seed: int,
    n_periods: int = 2000,
    kind: str = "steps",
    noise: SensorNoise | None = None,
    preamble_periods: int = 25,
    with_pressure: bool = True,
    with_currents: bool = False,
) -> tuple[BenchLog, np.ndarray]:
    """Simulate a bench experiment on ``params`` and return the noisy log and the true states.

    Args:
        params: the "real" plant.
        seed: seed of the input sequence and the noise.
        n_periods: rows of the log (PWM periods).
        kind: ``"steps"`` (3.3, calibration) or ``"random"`` (4.2, validation).
        noise: sensor model (default :class:`SensorNoise`).
        preamble_periods: leading periods with the exhaust valve fully open.
        with_pressure: write a ``pressure_pa`` column.
        with_currents: write the coil-current columns.

    Returns:
        (log, states): ``states`` is the (n, N_STATE) noiseless truth at each row.
    """
    if kind not in KINDS:
        raise ValueError(f"kind={kind!r} must be one of {KINDS}")
    if n_periods < preamble_periods + 2:
        raise ValueError(f"n_periods={n_periods} must exceed preamble_periods + 1")
    noise = noise or SensorNoise()
    rng = np.random.default_rng(seed)
    stroke = params.cylinder.stroke_m
    blocks = _blocks_steps if kind == "steps" else _blocks_random
    pre = np.zeros((preamble_periods, 2))
    pre[:, 1] = 1.0
    duties = [pre]
    states = [simulate_log(params, np.vstack([pre, [0.0, 0.0]]), rest_state(params, 0.0))]
    total, memo = preamble_periods, {}
    while total < n_periods:
        y = states[-1][-1]
        d = blocks(rng, float(y[L.X_CYL]), stroke, memo)
        s = simulate_log(params, np.vstack([d, [0.0, 0.0]]), y)
        duties.append(d)
        states.append(s[1:])
        total += len(d)
    duty = np.vstack(duties)[:n_periods]
    # states[0] holds t_0..t_pre, every later block starting at t_k its t_{k+1}..t_{k+len}
    truth = np.vstack(states)[:n_periods]
    t = np.arange(n_periods) * params.period_s
    x = _quantise(
        truth[:, L.X_CYL] + rng.normal(0.0, noise.position_std_m, n_periods),
        noise.position_quantum_m,
    )
    pres = None
    if with_pressure:
        pres = _quantise(
            truth[:, L.P_CYL] + rng.normal(0.0, noise.pressure_std_pa, n_periods),
            noise.pressure_quantum_pa,
        )
    log = BenchLog(
        time_s=t,
        duties=duty,
        position_m=x,
        pressure_pa=pres,
        current_supply_a=truth[:, L.I_SUP].copy() if with_currents else None,
        current_exhaust_a=truth[:, L.I_EXH].copy() if with_currents else None,
        source=f"<generated {kind} seed={seed}>",
    )
    return log, truth


def perturb(
    params: PlantParams,
    seed: int,
    names: str | list[str] = "static",
    magnitude: tuple[float, float] = (0.2, 0.3),
) -> tuple[PlantParams, dict[str, float]]:
    """Scale each fit parameter by 1 ± U(magnitude) (random sign; flipped if out of bounds).

    Returns:
        (perturbed params, {parameter name: factor}).
    """
    fit = fp.resolve(names)
    lo, hi = fp.bounds(params, fit)
    rng = np.random.default_rng(seed)
    theta, factors = [], {}
    for j, p in enumerate(fit):
        m = rng.uniform(*magnitude)
        f = 1.0 + m if rng.random() < 0.5 else 1.0 - m
        if not lo[j] <= math.log(f) <= hi[j]:
            f = 2.0 - f
        theta.append(math.log(f))
        factors[p.name] = f
    return fp.apply(params, fit, np.array(theta)), factors


def write_bench_log(
    log: BenchLog, path: str | Path, params: PlantParams, meta: dict[str, Any]
) -> Path:
    """Write ``path`` (CSV) and its sidecar ``path.with_suffix('.yaml')``.

    The sidecar holds the true parameters under ``plant:`` (so
    ``PlantParams.from_yaml(sidecar)`` gives the true plant) and ``generator:`` metadata.
    """
    path = Path(path)
    write_log(log, path)
    side = path.with_suffix(".yaml")
    with atomic_write(side) as fh:
        yaml.safe_dump({"generator": meta, "plant": params.to_dict()}, fh, sort_keys=False)
    return side


def noise_dict(noise: SensorNoise) -> dict[str, float]:
    return {k: float(v) for k, v in asdict(noise).items()}
