"""Fixtures shared by every test directory."""

from __future__ import annotations

import dataclasses

import pytest

from pneumo_env.params import PlantParams

# The parameters the "v1" candidate changes, with today's value and the candidate's. Both sets
# are built explicitly on top of PlantParams(), so tests that take ``plant_set`` check both
# whichever of the two the package defaults are.
_VALVE = {
    "current": {
        "turns": 4400.0,
        "orifice_diameter_m": 2.0e-3,
        "spring_preload_n": 4.6,
        "stroke_m": 0.5e-3,
    },
    "v1": {
        "turns": 4050.0,
        "orifice_diameter_m": 2.19e-3,
        "spring_preload_n": 4.90,
        "stroke_m": 0.475e-3,
    },
}
_EXHAUST_CD = {"current": 0.8, "v1": 0.64}
_CYLINDER_SPRING = {"current": 27e3, "v1": 31.2e3}
PLANT_SETS = tuple(_VALVE)


def make_plant_set(name: str) -> PlantParams:
    """The ``current`` or ``v1`` nominal parameter set."""
    b = PlantParams()
    supply = dataclasses.replace(b.supply, **_VALVE[name])
    exhaust = dataclasses.replace(
        b.exhaust, discharge_coefficient=_EXHAUST_CD[name], **_VALVE[name]
    )
    cylinder = dataclasses.replace(b.cylinder, spring_rate_n_per_m=_CYLINDER_SPRING[name])
    return b.replace(supply=supply, exhaust=exhaust, cylinder=cylinder)


@pytest.fixture(params=PLANT_SETS)
def plant_set(request: pytest.FixtureRequest) -> PlantParams:
    """Each nominal parameter set in turn: today's and the v1 candidate."""
    return make_plant_set(request.param)


@pytest.fixture
def plant_set_named():
    """``plant_set_named(name)``: the ``current`` or ``v1`` set by name."""
    return make_plant_set
