"""The feedforward identification of 6.6.1."""

from __future__ import annotations

import numpy as np
import yaml

from baselines import tuned_dir
from baselines.identification import (
    IdentificationSettings,
    evaluate_curve,
    fit_curve,
    identify_feedforward,
)

SHIPPED = tuned_dir() / "feedforward_nominal.yaml"


def test_supply_rises_and_exhaust_falls_with_position() -> None:
    out = identify_feedforward(positions=(0.1, 0.5, 0.9), settings=IdentificationSettings(tol=0.01))
    assert np.all(np.diff(out["supply_duty"]) > 0)
    assert np.all(np.diff(out["exhaust_duty"]) < 0)
    # thesis 6.6.1: ~20 % at the bottom, ~30 % at the top for supply; the reverse for exhaust
    assert 0.15 < out["supply_duty"][0] < out["supply_duty"][-1] < 0.35
    assert 0.15 < out["exhaust_duty"][-1] < out["exhaust_duty"][0] < 0.35


def test_shipped_curves_are_monotone() -> None:
    data = yaml.safe_load(SHIPPED.read_text())
    y = np.linspace(0, 1, 11)
    sup = [evaluate_curve(tuple(data["supply_feedforward"]), v) for v in y]
    exh = [evaluate_curve(tuple(data["exhaust_feedforward"]), v) for v in y]
    assert np.all(np.diff(sup) > 0) and np.all(np.diff(exh) < 0)


def test_fit_recovers_a_polynomial() -> None:
    x = np.linspace(0, 1, 9)
    coef = fit_curve(x, 0.2 + 0.1 * x - 0.05 * x**2, degree=2)
    assert np.allclose(coef, (0.2, 0.1, -0.05))
    assert evaluate_curve(coef, 0.5) == 0.2 + 0.05 - 0.0125 or np.isclose(
        evaluate_curve(coef, 0.5), 0.2375
    )
