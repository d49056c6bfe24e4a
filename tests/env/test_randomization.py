"""Domain-randomisation config: validation, YAML, draws."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pneumo_env.params import PlantParams
from pneumo_env.randomization import TRAINING, RandomizationConfig, make_randomization

ROOT = Path(__file__).resolve().parents[2]


def test_default_is_off() -> None:
    base = PlantParams()
    params, noise = RandomizationConfig().sample(np.random.default_rng(0), base)
    assert params is base and noise is None
    assert not RandomizationConfig().enabled


def test_yaml_equals_training_config() -> None:
    assert RandomizationConfig.from_yaml(ROOT / "configs/randomization_default.yaml") == TRAINING


@pytest.mark.parametrize(
    ("data", "field"),
    [
        ({"supply_coil_temperature_c": (100.0, 20.0)}, "supply_coil_temperature_c"),
        ({"exhaust_coil_temperature_c": (-300.0, 20.0)}, "exhaust_coil_temperature_c"),
        ({"supply_pressure_pa": (9e5, 8e5)}, "supply_pressure_pa"),
        ({"friction_scale": (-1.0, 1.0)}, "friction_scale"),
        ({"supply_diode_probability": 1.5}, "supply_diode_probability"),
        ({"spring_preload_spread": 1.0}, "spring_preload_spread"),
        ({"coil_temperature": (0, 1)}, "coil_temperature"),
    ],
)
def test_bad_config_names_the_field(data: dict, field: str) -> None:
    with pytest.raises(ValueError, match=field):
        RandomizationConfig.from_dict(data)


def test_unknown_yaml_key(tmp_path) -> None:
    path = tmp_path / "r.yaml"
    path.write_text("randomization:\n  friction_scael: [0.5, 1.5]\n")
    with pytest.raises(ValueError, match="friction_scael"):
        make_randomization(str(path))


def test_draws_are_in_range_and_deterministic() -> None:
    base = PlantParams()
    draws = [TRAINING.sample(np.random.default_rng(s), base) for s in range(50)]
    again = TRAINING.sample(np.random.default_rng(0), base)
    assert draws[0] == again
    temps = [p.supply.coil_temperature_k - 273.15 for p, _ in draws]
    assert min(temps) >= -20.0 and max(temps) <= 120.0
    assert {p.exhaust.off_phase for p, _ in draws} == {"diode", "clamp"}
    pressures = [p.supply_pressure_pa for p, _ in draws]
    assert min(pressures) >= 7.0e5 and max(pressures) <= 8.5e5
    assert all(0.0 <= n <= 0.005 for _, n in draws)
