"""The ``make-logs`` and ``calibrate`` commands, end to end on short logs."""

from __future__ import annotations

import json
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import pneumo_env  # noqa: F401  (registers the IDs)
from pneumo_env.calibration.cli import EXIT_BAD_INPUT, EXIT_NOT_CONVERGED, main
from pneumo_env.params import PlantParams

CD = "supply.discharge_coefficient,exhaust.discharge_coefficient"


@pytest.fixture(scope="module")
def small_logs(tmp_path_factory):
    d = tmp_path_factory.mktemp("cli")
    rc = main(
        [
            "make-logs",
            "--out",
            str(d),
            "--seed",
            "5",
            "--perturb",
            "0.25",
            "--fit",
            CD,
            "--periods",
            "500",
            "--validation-periods",
            "400",
        ]
    )
    assert rc == 0
    return d


def test_make_logs_writes_csv_and_true_params(small_logs):
    for name in ("calibration", "validation"):
        assert (small_logs / f"{name}.csv").is_file()
        true = PlantParams.from_yaml(small_logs / f"{name}.yaml")
        assert true.supply.discharge_coefficient != PlantParams().supply.discharge_coefficient
    header = (small_logs / "calibration.csv").read_text().splitlines()[0]
    assert header.startswith("time_s,duty_supply,duty_exhaust,position_m")


def test_calibrate_writes_loadable_params_report_and_plot(small_logs, tmp_path, capsys):
    out = tmp_path / "fitted.yaml"
    rc = main(
        [
            "calibrate",
            "--log",
            str(small_logs / "calibration.csv"),
            "--validate",
            str(small_logs / "validation.csv"),
            "--out",
            str(out),
            "--fit",
            CD,
            "--starts",
            "1",
        ]
    )
    assert rc == 0, capsys.readouterr().err
    fitted = PlantParams.from_yaml(out)
    true = PlantParams.from_yaml(small_logs / "calibration.yaml")
    for v in ("supply", "exhaust"):
        got = getattr(fitted, v).discharge_coefficient
        assert got == pytest.approx(getattr(true, v).discharge_coefficient, rel=0.02)
    rep = json.loads((tmp_path / "fitted.report.json").read_text())
    assert rep["converged"] and rep["validation_errors"]["mean_relative_error"] < 0.01
    assert rep["truth"]["supply.discharge_coefficient"] == true.supply.discharge_coefficient
    assert {r["name"] for r in rep["parameters"]} == set(CD.split(","))
    assert "Table 4.1" in (tmp_path / "fitted.report.md").read_text()
    assert (tmp_path / "fitted.validation.png").stat().st_size > 10_000
    env = gym.make("PneumoActuator-v1", params=str(out))
    obs, _ = env.reset(seed=0)
    obs, *_ = env.step(np.zeros(1, dtype=np.float32))
    assert np.all(np.isfinite(obs))
    assert env.unwrapped.base_params == fitted
    env.close()


def test_non_converging_fit_writes_no_parameter_file(small_logs, tmp_path, capsys):
    out = tmp_path / "fitted.yaml"
    rc = main(
        [
            "calibrate",
            "--log",
            str(small_logs / "calibration.csv"),
            "--out",
            str(out),
            "--fit",
            CD,
            "--starts",
            "1",
            "--max-nfev",
            "1",
        ]
    )
    assert rc == EXIT_NOT_CONVERGED
    assert not out.exists()
    assert "did not converge" in capsys.readouterr().err
    assert "NOT CONVERGED" in (tmp_path / "fitted.report.md").read_text()


def test_bad_log_exits_with_named_column(tmp_path, capsys):
    bad = tmp_path / "bad.csv"
    bad.write_text("time_s,duty_supply,duty_exhaust,position_m\n0,0.5,0,0\n0.02,1.5,0,0\n")
    rc = main(["calibrate", "--log", str(bad), "--out", str(tmp_path / "f.yaml")])
    assert rc == EXIT_BAD_INPUT
    assert "'duty_supply', row 1" in capsys.readouterr().err
    assert not (tmp_path / "f.yaml").exists()


def test_unknown_fit_parameter_is_bad_input(small_logs, tmp_path, capsys):
    rc = main(
        [
            "calibrate",
            "--log",
            str(small_logs / "calibration.csv"),
            "--out",
            str(tmp_path / "f.yaml"),
            "--fit",
            "bogus",
        ]
    )
    assert rc == EXIT_BAD_INPUT
    assert "unknown fit parameter 'bogus'" in capsys.readouterr().err


def test_default_config_matches_fit_options():
    import yaml

    from pneumo_env.calibration.fit import FitOptions

    path = Path(__file__).parents[2] / "configs" / "calibration_default.yaml"
    doc = yaml.safe_load(path.read_text())
    assert FitOptions.from_dict(doc["fit"]) == FitOptions()


def test_config_and_flag_override(small_logs, tmp_path, capsys):
    cfg = tmp_path / "cfg.yaml"
    cfg.write_text(f"fit:\n  names: [{CD}]\n  starts: 1\n  max_nfev: 1\n")
    out = tmp_path / "fitted.yaml"
    args = [
        "calibrate",
        "--log",
        str(small_logs / "calibration.csv"),
        "--out",
        str(out),
        "--config",
        str(cfg),
    ]
    assert main(args) == EXIT_NOT_CONVERGED  # max_nfev 1 from the config
    rep = json.loads((tmp_path / "fitted.report.json").read_text())
    assert rep["meta"]["fit"] == CD and rep["meta"]["starts"] == 1
    assert main([*args, "--max-nfev", "40"]) == 0 and out.exists()
    cfg.write_text("fit:\n  stars: 3\n")
    assert main(args) == EXIT_BAD_INPUT
    assert "FitOptions has no field 'stars'" in capsys.readouterr().err
