"""docs/model.md and docs/parameters.md agree with the code they describe."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

import pytest

from pneumo_env.params import PlantParams, SolverParams

DOCS = Path(__file__).resolve().parents[2] / "docs"
MODEL_MD = DOCS / "model.md"


def _param_table():
    path = Path(__file__).resolve().parents[2] / "scripts" / "param_table.py"
    spec = importlib.util.spec_from_file_location("param_table", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_parameters_md_is_regenerated() -> None:
    text = (DOCS / "parameters.md").read_text(encoding="utf-8")
    assert text == _param_table().render(), "run scripts/param_table.py > docs/parameters.md"


@pytest.mark.parametrize("field", ["fine_step_s", "piston_step_s", "coarse_step_s"])
def test_model_md_gives_the_solver_steps_of_the_code(field: str) -> None:
    text = MODEL_MD.read_text(encoding="utf-8")
    m = re.search(rf"`{field}` = ([0-9.]+) (µs|ms)", text)
    assert m, f"docs/model.md does not state {field}"
    value = float(m.group(1)) * (1e-6 if m.group(2) == "µs" else 1e-3)
    assert value == pytest.approx(getattr(SolverParams(), field), rel=1e-12)


def test_model_md_pressures_at_x0_match_the_parameters() -> None:
    """2.001 bar spring balance, 2.205 bar break-away from x = 0 (thesis 5.5)."""
    pp = PlantParams()
    c = pp.cylinder
    text = MODEL_MD.read_text(encoding="utf-8")
    balance = pp.rest_pressure_pa
    breakaway = balance + c.static_friction_n / c.piston_area_m2
    assert f"{balance / 1e5:.3f} bar" in text
    assert f"{breakaway / 1e5:.3f} bar" in text
