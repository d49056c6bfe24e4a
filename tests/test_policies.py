"""Policy names to policies (pneumo_env/policies.py): controllers, ``<controller>:<file>``."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from baselines import make_config
from pneumo_env.evaluation.suite import Job, run_job
from pneumo_env.policies import make_policy

REPO = Path(__file__).resolve().parents[1]


def test_controller_with_a_config_file_uses_that_config(tmp_path: Path) -> None:
    tuned = make_config("pid")
    path = tmp_path / "pid_slow.yaml"
    path.write_text(f"plant_version: v1\ngain_supply: {tuned.gain_supply / 4}\n")
    slow = make_policy(f"pid:{path}")
    assert slow.config.gain_supply == pytest.approx(tuned.gain_supply / 4, rel=1e-12)
    assert slow.config.gain_exhaust == make_config("pid", {}).gain_exhaust  # field default
    a = run_job(Job("pid", "step_ladder", "nominal", (1000,), steps=400))[0]
    b = run_job(Job(f"pid:{path}", "step_ladder", "nominal", (1000,), steps=400))[0]
    assert b["policy"] == f"pid:{path}"
    assert a["mean_abs_error_pct"] != b["mean_abs_error_pct"]  # a different controller ran


def test_shipped_oracle_config_is_the_fine_band_oracle() -> None:
    oracle = make_policy(f"oracle:{REPO / 'configs' / 'oracle' / 'oracle_fine.yaml'}")
    assert oracle.config.fine_band == (0.15, 0.40, 0.01)
    assert oracle.config.opening_weight == 0.01
    assert np.isin(0.17, np.round(oracle.config.grid(), 6))


@pytest.mark.parametrize(
    ("spec", "error", "message"),
    [
        ("oracle:", ValueError, "unknown policy 'oracle:'"),
        ("pidd:x.yaml", ValueError, "unknown policy 'pidd:x.yaml'"),
        ("pid:missing.yaml", ValueError, "missing.yaml: cannot read the YAML file"),
    ],
)
def test_bad_policy_names_are_errors(spec: str, error: type, message: str) -> None:
    with pytest.raises(error, match=re.escape(message)):
        make_policy(spec)


def test_config_file_of_another_controller_is_an_error_naming_the_field() -> None:
    path = REPO / "configs" / "oracle" / "oracle_fine.yaml"
    with pytest.raises(ValueError, match="PIDConfig has no field 'fine_band'"):
        make_policy(f"pid:{path}")
