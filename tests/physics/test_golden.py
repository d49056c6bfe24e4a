"""Golden trajectories: the integrator's output pinned bit for bit.

A fixed seeded duty sequence (both valves, holds of 1-5 periods, both valves at once
20 % of the time) is run from rest at 30 % stroke on four plants. The final state
(as ``float.hex``), the opening counts, the substeps taken and a SHA-256 of every
period-end state (little-endian float64) were recorded before the index contracts
moved into ``physics/layout.py`` (on commit 93bdc52); any change to the numbers the
kernels produce, however small, fails here. A deliberate change of the model must
re-record them and say so in its commit.
"""

from __future__ import annotations

import dataclasses
import hashlib

import numpy as np
import pytest

from pneumo_env.params import PlantParams, plant_params
from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import step_period
from pneumo_env.plant import Plant, rest_state

NOMINAL = plant_params("v0")  # recorded (golden) / sized on the v0 nominal at 93bdc52


def _both_valves(**changes) -> PlantParams:
    return NOMINAL.replace(
        supply=dataclasses.replace(NOMINAL.supply, **changes),
        exhaust=dataclasses.replace(NOMINAL.exhaust, **changes),
    )


CASES = {
    "nominal": NOMINAL,
    "diode_380k": _both_valves(off_phase="diode", coil_temperature_k=380.0),
    "zero": _both_valves(off_phase="zero"),
    "thermal": NOMINAL.replace(thermal_model=True),
}

# name: (final state as float.hex, openings, substeps, sha256 of the period-end states)
GOLDEN = {
    "nominal": (
        ["0x0.0p+0", "0x0.0p+0", "0x0.0p+0", "0x0.0p+0", "0x0.0p+0", "0x0.0p+0",
         "0x1.aba18eac85724p-6", "0x1.1fc0cc29a2a92p-9", "0x1.178580f33bca2p+19",
         "0x1.2526666666666p+8", "0x1.0000000000000p+0", "0x1.0000000000000p+0"],
        [96, 64],
        14031,
        "420fe1d5750f1633b1045a399c659fa04325ca96552e9a9a40866df2f5d2bc0f",
    ),
    "diode_380k": (
        ["0x1.0ce9d7bae2660p-7", "0x0.0p+0", "0x0.0p+0", "0x0.0p+0", "0x0.0p+0", "0x0.0p+0",
         "0x1.af993c00d6cb9p-6", "0x0.0p+0", "0x1.1951fd41b3216p+19",
         "0x1.2526666666666p+8", "0x1.0000000000000p+0", "0x1.0000000000000p+0"],
        [101, 64],
        14656,
        "12c95b4dab3fec0b1d46be7cd227e02f9e3a4dd5b6e3dbaf67a587604257c11e",
    ),
    "zero": (
        ["0x1.1d659fe63d1f3p-5", "0x0.0p+0", "0x0.0p+0", "0x1.9b354a3a8ea86p-7", "0x0.0p+0",
         "0x0.0p+0", "0x1.a76ef7aaa9769p-6", "0x1.ef31935494530p-6", "0x1.1607802a651a5p+19",
         "0x1.2526666666666p+8", "0x1.0000000000000p+0", "0x1.0000000000000p+0"],
        [96, 62],
        14783,
        "c7bc62d8af5a5cc4d71bce35d1adf234b292041c36b1a365e78120831e24867e",
    ),
    "thermal": (
        ["0x0.0p+0", "0x0.0p+0", "0x0.0p+0", "0x0.0p+0", "0x0.0p+0", "0x0.0p+0",
         "0x1.95f7a3866622ep-6", "0x0.0p+0", "0x1.0db06123f39b7p+19",
         "0x1.1c61979eb2d1cp+8", "0x1.0000000000000p+0", "0x1.0000000000000p+0"],
        [98, 64],
        16667,
        "e39c5c7e26313f7d10d28df3596b89ce64eaafcdfc4510ed0a79883a3ae0d162",
    ),
}  # fmt: skip


def duty_sequence(n: int) -> np.ndarray:
    """(n, 2) duties from a fixed seed: idle 15 %, both valves 20 %, one valve otherwise."""
    rng = np.random.default_rng(20240607)
    duties = np.zeros((n, 2))
    k = 0
    while k < n:
        m = int(rng.integers(1, 6))
        r = rng.random()
        if r < 0.15:
            pass
        elif r < 0.35:
            duties[k : k + m] = rng.uniform(0.0, 1.0, 2)
        elif r < 0.7:
            duties[k : k + m, 0] = rng.uniform(0.0, 1.0)
        else:
            duties[k : k + m, 1] = rng.uniform(0.0, 1.0)
        k += m
    return duties


@pytest.mark.parametrize("name", sorted(CASES))
def test_trajectory_is_bit_identical_to_the_recording(name: str) -> None:
    params = CASES[name]
    p = params.to_array()
    y = rest_state(params, 0.3 * params.cylinder.stroke_m)
    counts = np.zeros(2, dtype=np.int64)
    trace = np.empty((0, L.N_TRACE_COLS))
    ntrace = np.zeros(1, dtype=np.int64)
    digest = hashlib.sha256()
    substeps = 0
    for ds, de in duty_sequence(240):
        n = step_period(y, p, ds, de, counts, trace, ntrace)
        assert n >= 0, f"status {n}"
        substeps += n
        digest.update(y.astype("<f8").tobytes())
    final_hex, openings, expected_substeps, sha = GOLDEN[name]
    assert [float(v).hex() for v in y] == final_hex
    assert counts.tolist() == openings
    assert substeps == expected_substeps
    assert digest.hexdigest() == sha


def test_golden_sequence_exercises_both_valves_and_the_piston() -> None:
    """The recording is only worth pinning if the sequence moves everything."""
    d = duty_sequence(240)
    assert (d[:, 0] > 0.5).sum() > 30 and (d[:, 1] > 0.5).sum() > 30
    assert ((d[:, 0] > 0) & (d[:, 1] > 0)).sum() > 20
    for name, (_, openings, _, _) in GOLDEN.items():
        assert min(openings) > 50, name


@pytest.mark.parametrize("name", ["nominal", "thermal"])
def test_plant_step_reproduces_the_recording(name: str) -> None:
    """The same recording through ``Plant.step`` (``physics/run.py``), not the bare kernel."""
    params = CASES[name]
    plant = Plant(params, position_m=0.3 * params.cylinder.stroke_m)
    digest = hashlib.sha256()
    openings = np.zeros(2, dtype=np.int64)
    substeps = 0
    for ds, de in duty_sequence(240):
        r = plant.step(ds, de)
        openings += r.openings
        substeps += r.substeps
        digest.update(plant.state.astype("<f8").tobytes())
    _, expected_openings, expected_substeps, sha = GOLDEN[name]
    assert openings.tolist() == expected_openings
    assert substeps == expected_substeps
    assert digest.hexdigest() == sha
