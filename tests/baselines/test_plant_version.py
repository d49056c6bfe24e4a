"""Configs say which nominal plant they were tuned for; another (or none) is not silent."""

from __future__ import annotations

import warnings
from pathlib import Path

import pytest
import yaml

from baselines import (
    CONTROLLERS,
    PlantVersionWarning,
    check_plant_version,
    make_config,
    tuned_config_file,
)
from pneumo_env.benchmark import split_of
from pneumo_env.params import LATEST_PLANT_VERSION, PLANT_VERSIONS

TUNED = tuple(n for n in CONTROLLERS if n != "oracle")
"""Controllers with a tuned (or derived) config file; the oracle has none."""
PID = {"gain_supply": 5.0, "gain_exhaust": 6.0}


def _yaml(tmp_path: Path, data: dict) -> Path:
    path = tmp_path / "pid.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_the_warning_is_a_filterable_user_warning() -> None:
    assert issubclass(PlantVersionWarning, UserWarning)
    assert PlantVersionWarning is not UserWarning


def test_a_config_tuned_for_an_older_plant_warns(tmp_path: Path) -> None:
    older = [v for v in PLANT_VERSIONS if v != LATEST_PLANT_VERSION]
    assert older, PLANT_VERSIONS  # there is an older plant to be tuned for
    path = _yaml(tmp_path, {"plant_version": older[0], **PID})
    with pytest.warns(PlantVersionWarning, match=f"tuned for plant '{older[0]}'"):
        cfg = make_config("pid", path)
    assert cfg.gain_supply == 5.0  # the config still loads: a warning, not an error


def test_a_config_without_plant_version_warns_that_its_plant_is_unknown(tmp_path: Path) -> None:
    path = _yaml(tmp_path, PID)
    with pytest.warns(PlantVersionWarning, match="no plant_version.*unknown"):
        make_config("pid", path)
    with pytest.warns(PlantVersionWarning, match=str(path)):  # names the file
        make_config("pid", str(path))


def test_a_config_tuned_for_the_latest_plant_is_silent(tmp_path: Path) -> None:
    path = _yaml(tmp_path, {"plant_version": LATEST_PLANT_VERSION, **PID})
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert make_config("pid", path).gain_exhaust == 6.0


def test_a_mapping_is_checked_only_if_it_names_a_plant() -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error", PlantVersionWarning)
        make_config("pid", PID)  # built in code: no tuning plant to check
    with pytest.warns(PlantVersionWarning, match="'v0'"):
        make_config("pid", {"plant_version": "v0", **PID})
    with pytest.warns(PlantVersionWarning, match="'v9'"):
        check_plant_version("x.yaml", {"plant_version": "v9"})


@pytest.mark.parametrize("name", TUNED)
def test_every_shipped_config_is_tuned_for_the_latest_plant_on_train_references(
    name: str,
) -> None:
    """The shipped files load silently, and their tuning references are TRAIN members only
    (the benchmark evaluates TEST members, seeds 1000-1999)."""
    data = yaml.safe_load(tuned_config_file(name).read_text())
    assert data["plant_version"] == LATEST_PLANT_VERSION
    tuning = data["tuning"]
    assert tuning["plant_version"] == LATEST_PLANT_VERSION
    assert tuning["env_id"].endswith(f"-{LATEST_PLANT_VERSION}")
    assert tuning["references"], tuning
    for ref in tuning["references"]:
        assert split_of(ref["family"], ref["seed"]) == "train", ref
    with warnings.catch_warnings():
        warnings.simplefilter("error", PlantVersionWarning)
        make_config(name)
