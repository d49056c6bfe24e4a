"""Fuzzy inference (6.10)-(6.16) and the ECU map (6.4.8)."""

from __future__ import annotations

import numpy as np
import pytest

from baselines.fuzzy import FuzzyConfig, FuzzyIController, FuzzyInference, FuzzyMap, ramp


def test_membership_of_6_6_and_6_7() -> None:
    assert ramp(0.04, 0.02, 0.06) == pytest.approx(0.5)  # the thesis's e = 0.04 example
    assert ramp(45.0, 10.0, 80.0) == pytest.approx(0.5)


def test_exact_inference_shape() -> None:
    inf = FuzzyInference(FuzzyConfig())
    assert inf.output(0.0, 0.5) == 0.0
    assert inf.output(0.06, 0.5) > inf.output(0.02, 0.5) > 0.0
    assert inf.output(-0.06, 0.5) < inf.output(-0.02, 0.5) < 0.0
    assert inf.output(0.02, 1.0) > inf.output(0.02, 0.0)  # rule 6: larger y, larger duty


def test_map_approaches_exact_inference() -> None:
    cfg = FuzzyConfig()
    inf = FuzzyInference(cfg)
    rng = np.random.default_rng(0)
    points = np.column_stack([rng.uniform(-0.06, 0.06, 300), rng.uniform(0, 1, 300)])
    exact = np.array([inf.output(e, y) for e, y in points])
    errors = []
    for n_e, n_y in ((5, 3), (13, 5), (49, 11), (193, 21)):
        m = FuzzyMap(inf, n_e, n_y)
        approx = np.array([m.output(e, y) for e, y in points])
        errors.append(float(np.mean(np.abs(approx - exact))))
    assert all(b < a for a, b in zip(errors, errors[1:], strict=False)), errors
    assert errors[-1] < 0.2 * errors[0] and errors[-1] < 0.01, errors


def test_exact_mode_uses_no_map() -> None:
    c = FuzzyIController(FuzzyConfig(map_errors=0))
    assert c.map is None
    assert c.fuzzy_output(0.03, 0.5) == pytest.approx(c.inference.output(0.03, 0.5))
