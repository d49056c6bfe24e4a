"""scripts/tune_baselines.py: TRAIN references only, identified fields of the right plant, and a
written config whose recorded objective reproduces."""

from __future__ import annotations

import importlib.util
import warnings
from pathlib import Path

import pytest
import yaml

from baselines import make_config
from pneumo_env.benchmark import split_of

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("tune", ROOT / "scripts" / "tune_baselines.py")
tune = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(tune)


def test_default_tuning_references_are_train_members() -> None:
    assert {r.family for r in tune.TUNING_REFERENCES} >= {"driving_thesis", "driving_smooth"}
    for ref in tune.TUNING_REFERENCES:
        assert split_of(ref.family, ref.seed) == "train", ref
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        tune.check_references(tune.TUNING_REFERENCES)


def test_a_test_member_is_refused_and_a_member_of_no_split_warns() -> None:
    with pytest.raises(ValueError, match="TEST member"):
        tune.check_references((tune.TuningReference("chirp", 1005, 10.0),))
    with pytest.warns(UserWarning, match="neither split"):
        tune.check_references((tune.TuningReference("driving_thesis", 1, 600.0),))
    with pytest.raises(SystemExit):  # the command line refuses it too (argparse error)
        tune.main(["pid", "--samples", "0", "--reference", "sine:1000:5"])


def test_reference_argument_is_parsed_and_checked() -> None:
    assert tune.parse_reference("chirp:10000:60") == ("chirp", 10000, 60.0)
    with pytest.raises(Exception, match="family:seed:duration_s"):
        tune.parse_reference("chirp:10000")
    with pytest.raises(ValueError, match="valid"):
        tune.parse_reference("no_such_family:10000:5")


def test_identified_fields_must_come_from_the_same_plant(tmp_path: Path) -> None:
    path = tmp_path / "ff.yaml"
    path.write_text(yaml.safe_dump({"plant_version": "v0", "supply_feedforward": [0.2]}))
    with pytest.raises(ValueError, match="plant_version='v0'.*'v1'"):
        tune.identified_fields("p_feedforward", path, "v1")
    assert tune.identified_fields("pid", path, "v1") == {}  # nothing identified in a PID


def test_written_config_loads_and_its_objective_reproduces(tmp_path: Path) -> None:
    out = tmp_path / "pff.yaml"
    argv = ["p_feedforward", "--samples", "1", "--seed", "3", "--reference", "chirp:10000:4"]
    assert tune.main([*argv, "--out", str(out)]) == 0
    data = yaml.safe_load(out.read_text())
    assert data["plant_version"] == "v1" and data["tuning"]["plant_version"] == "v1"
    assert data["tuning"]["references"] == [
        {"family": "chirp", "seed": 10000, "split": "train", "duration_s": 4.0}
    ]
    assert data["tuning"]["command"].startswith("python scripts/tune_baselines.py p_feedforward")
    ff = yaml.safe_load(tune.FEEDFORWARD_FILE.read_text())
    assert data["supply_feedforward"] == ff["supply_feedforward"]  # identified, not tuned
    cfg = make_config("p_feedforward", out)
    refs = {r: tune.reference_samples(r) for r in (tune.TuningReference("chirp", 10000, 4.0),)}
    again = tune.score("p_feedforward", cfg, refs, 0.05, "PneumoDrivingCase-v1")
    assert again["objective"] == pytest.approx(data["tuning"]["objective"], abs=1e-5)
