"""The full 1800 s driving case (slow): the tuned P + feedforward beats PID and fuzzy-I."""

from __future__ import annotations

import pytest

from baselines import make_policy
from pneumo_env.evaluation.runner import run_episode
from pneumo_env.evaluation.scenarios import cycle_metrics


@pytest.mark.slow
def test_p_feedforward_beats_pid_and_fuzzy_on_the_driving_case() -> None:
    mre = {
        name: cycle_metrics(run_episode(make_policy(name)))["mean_rel_error_pct"]
        for name in ("pid", "fuzzy_i", "p_feedforward")
    }
    assert mre["p_feedforward"] < min(mre["pid"], mre["fuzzy_i"]), mre
    assert max(mre.values()) < 2.04, mre  # all below the thesis's simulated 2.04 % (Table 6.1)
