"""Fit parameters by name: groups, aliases, shared valve fields, bounds."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pneumo_env.calibration import parameters as fp
from pneumo_env.params import PlantParams


def test_groups_are_table_3_2():
    assert [p.name for p in fp.resolve("static")] == list(fp.STATIC)
    assert len(fp.resolve("all")) == 8
    assert [p.name for p in fp.resolve("A_p,x_0,m_piston")] == [
        "pole_area_m2",
        "air_gap_m",
        "cylinder.piston_mass_kg",
    ]


def test_shared_valve_field_scales_both_valves():
    base = PlantParams()
    fit = fp.resolve("spring_rate_n_per_m,supply.discharge_coefficient")
    p = fp.apply(base, fit, np.log([2.0, 0.5]))
    assert p.supply.spring_rate_n_per_m == p.exhaust.spring_rate_n_per_m == 1000.0
    assert p.supply.discharge_coefficient == pytest.approx(0.4)
    assert p.exhaust.discharge_coefficient == base.exhaust.discharge_coefficient


@pytest.mark.parametrize("bad", ["nonsense", "supply.nonsense", "valve.air_gap_m", ""])
def test_unknown_names_rejected(bad):
    with pytest.raises(ValueError, match="fit parameter"):
        fp.resolve(bad)


def test_overlap_rejected():
    with pytest.raises(ValueError, match="overlaps"):
        fp.resolve("air_gap_m,supply.air_gap_m")


def test_bounds_respect_physics():
    base = PlantParams()
    fit = fp.resolve("static")
    lo, hi = fp.bounds(base, fit)
    j = [p.name for p in fit].index("supply.discharge_coefficient")
    assert base.supply.discharge_coefficient * math.exp(hi[j]) < 1.0
    j = [p.name for p in fit].index("air_gap_m")
    assert base.supply.air_gap_m * math.exp(lo[j]) > base.supply.stroke_m
