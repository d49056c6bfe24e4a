"""Reward terms and the documented default trade-off."""

from __future__ import annotations

import pytest

from pneumo_env.reward import RewardWeights, reward_terms, total_reward


def test_one_opening_costs_one_percent_error_for_five_periods() -> None:
    w = RewardWeights()
    one_opening = reward_terms(w, 0.0, 1, 0.0)["valve_openings"]
    error = 5 * reward_terms(w, 0.01, 0, 0.0)["tracking_error"]
    assert one_opening == pytest.approx(error)


def test_terms_and_total() -> None:
    w = RewardWeights(error_weight=2.0, opening_weight=0.5, duty_weight=0.1, squared_error=True)
    terms = reward_terms(w, -0.1, 3, 0.4)
    assert terms == pytest.approx({"tracking_error": 0.02, "valve_openings": 1.5, "duty": 0.04})
    assert total_reward(terms) == pytest.approx(-1.56)


def test_negative_weight_raises() -> None:
    with pytest.raises(ValueError, match="duty_weight"):
        RewardWeights(duty_weight=-0.1)
