"""Fixtures for the calibration tests: one perturbed plant, its logs, one fit (module-wide)."""

from __future__ import annotations

import pytest

from pneumo_env.calibration.generator import generate_log, perturb, write_bench_log
from pneumo_env.params import PlantParams

PERTURB_SEED = 11


@pytest.fixture(scope="session")
def base_params() -> PlantParams:
    return PlantParams()


@pytest.fixture(scope="session")
def true_plant(base_params: PlantParams) -> tuple[PlantParams, dict[str, float]]:
    """The nominal plant with the static Table 3.2 parameters perturbed by 20-30 %."""
    return perturb(base_params, PERTURB_SEED, "static", (0.2, 0.3))


@pytest.fixture(scope="session")
def log_dir(tmp_path_factory, true_plant):
    """calibration.csv (steps, 3.3) and validation.csv (random, 4.2) with sidecars."""
    d = tmp_path_factory.mktemp("logs")
    params, factors = true_plant
    for name, kind, seed, n in (
        ("calibration", "steps", 12, 1200),
        ("validation", "random", 13, 1200),
    ):
        log, _ = generate_log(params, seed, n, kind)
        write_bench_log(log, d / f"{name}.csv", params, {"kind": kind, "seed": seed})
    return d
