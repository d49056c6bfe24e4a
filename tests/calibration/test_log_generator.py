"""The bench-log generator and the numba log driver."""

from __future__ import annotations

import numpy as np
import pytest

from pneumo_env.calibration.generator import SensorNoise, generate_log, perturb
from pneumo_env.calibration.simulation import simulate_log
from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.plant import rest_state, simulate


def test_driver_matches_plant_simulate():
    params = PlantParams()
    duties = np.random.default_rng(0).uniform(0, 1, (200, 2))
    states = simulate_log(params, duties, rest_state(params, 0.01))
    ref = simulate(params, duties[:-1], state=rest_state(params, 0.01))["states"]
    assert np.array_equal(states, ref)


@pytest.mark.parametrize("kind", ["steps", "random"])
def test_seeded_and_noisy(kind):
    params = PlantParams()
    a, truth = generate_log(params, 3, 400, kind)
    b, _ = generate_log(params, 3, 400, kind)
    c, _ = generate_log(params, 4, 400, kind)
    assert np.array_equal(a.position_m, b.position_m) and np.array_equal(a.duties, b.duties)
    assert not np.array_equal(a.duties, c.duties)
    q = SensorNoise().position_quantum_m
    assert np.allclose(a.position_m / q, np.round(a.position_m / q))
    err = a.position_m - truth[:, L.X_CYL]
    assert 0.5 * SensorNoise().position_std_m < err.std() < 1.5 * SensorNoise().position_std_m
    assert np.all(a.duties[:25] == [0.0, 1.0])  # preamble: exhaust open, known start
    assert truth[:, L.X_CYL].max() > 0.5 * params.cylinder.stroke_m  # covers the stroke


def test_steps_have_static_levels():
    log, truth = generate_log(PlantParams(), 1, 600, "steps")
    quiet = np.all(log.duties == 0.0, axis=1)
    assert quiet.mean() > 0.6
    assert np.all((log.duties[~quiet] >= 0.25) | (log.duties[~quiet] == 0.0))


def test_perturb_within_magnitude_and_bounds():
    base = PlantParams()
    true, factors = perturb(base, 0, "static", (0.2, 0.3))
    for f in factors.values():
        assert 0.2 <= abs(f - 1.0) <= 0.3
    assert true.supply.discharge_coefficient < 1.0
    assert true.supply.air_gap_m == true.exhaust.air_gap_m  # shared


def test_bad_kind():
    with pytest.raises(ValueError, match="kind"):
        generate_log(PlantParams(), 0, 100, "sine")
