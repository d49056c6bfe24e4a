"""The full 1800 s driving case (slow): the tuned P + feedforward against PID and fuzzy-I."""

from __future__ import annotations

import pytest

from baselines import make_policy
from pneumo_env.evaluation.runner import run_episode
from pneumo_env.evaluation.scenarios import cycle_metrics

ROUGHNESS_PCT = 0.03
"""Margin on (4.1) [points of %] within which two tuned controllers are not told apart on this
cycle: ±0.1 % changes of a tuned config's parameters move its (4.1) by 0.008-0.009 points
(standard deviation over 7 perturbations, p_feedforward and fuzzy_i on the v1 plant); 0.03 is
more than three of them."""


@pytest.mark.slow
def test_p_feedforward_beats_pid_and_fuzzy_on_the_driving_case() -> None:
    """On the shipped cycle (``PneumoDrivingCase-v1``), P + feedforward beats PID on (4.1),
    is as accurate as fuzzy-I within :data:`ROUGHNESS_PCT` while opening the valves less
    often, and every controller stays below the thesis's simulated 2.04 % (Table 6.1).

    On the v0 plant P + feedforward also beat fuzzy-I on (4.1) outright (0.166 % vs 0.231 %).
    On v1 the two are tied on (4.1) (0.181 % vs 0.170 %, within the roughness above): each
    opening is a discrete pulse of the plunger, so (4.1) is not smooth in the parameters and
    the order of two close controllers flips with ±0.1 % changes. What still separates them
    is the openings (≈ 2800 against ≈ 3900, stable under the same changes), which the tuning
    objective weighs; PID stays five standard deviations behind on (4.1).
    """
    rows = {
        name: cycle_metrics(run_episode(make_policy(name)))
        for name in ("pid", "fuzzy_i", "p_feedforward")
    }
    mre = {name: row["mean_rel_error_pct"] for name, row in rows.items()}
    openings = {name: row["openings_total"] for name, row in rows.items()}
    assert mre["p_feedforward"] < mre["pid"], mre
    assert mre["p_feedforward"] < mre["fuzzy_i"] + ROUGHNESS_PCT, mre
    assert openings["p_feedforward"] < openings["fuzzy_i"], openings
    assert max(mre.values()) < 2.04, mre  # all below the thesis's simulated 2.04 % (Table 6.1)
