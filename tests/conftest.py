"""Fixtures shared by every test directory."""

from __future__ import annotations

import pytest

from pneumo_env.params import PlantParams, plant_params

PLANT_SETS = ("v0", "v1")
"""The two nominal plant versions (:func:`pneumo_env.params.plant_params`)."""


def make_plant_set(name: str) -> PlantParams:
    """The nominal parameter set of plant version ``name``."""
    return plant_params(name)


@pytest.fixture(params=PLANT_SETS)
def plant_set(request: pytest.FixtureRequest) -> PlantParams:
    """Each nominal plant version in turn: v0 and v1."""
    return make_plant_set(request.param)


@pytest.fixture
def plant_set_named():
    """``plant_set_named(name)``: the ``v0`` or ``v1`` set by name."""
    return make_plant_set
