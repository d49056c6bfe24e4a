"""Fixtures for the controller tests."""

from __future__ import annotations

import numpy as np
import pytest

import pneumo_env  # noqa: F401  (registers the IDs)

CLASSIC = ("pid", "fuzzy_i", "p_feedforward", "gain_scheduled", "resistance_feedforward")


@pytest.fixture(params=CLASSIC)
def classic_name(request: pytest.FixtureRequest) -> str:
    return request.param


def obs(position: float, reference: float, prev: float = 0.0) -> np.ndarray:
    """A 4-entry observation (signed action mode, no options)."""
    return np.array([position, reference, reference - position, prev], dtype=np.float32)
