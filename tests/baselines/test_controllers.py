"""Every controller tracks steps on the nominal plant; API and config validation."""

from __future__ import annotations

import numpy as np
import pytest

from baselines import CONTROLLERS, make_config, make_policy
from baselines.integral import IntegralConfig
from baselines.pid import PIDConfig, PIDController
from pneumo_env.evaluation.metrics import step_response
from pneumo_env.evaluation.runner import run_step_test

STEPS = ((0.1, 0.5), (0.6, 0.3), (0.3, 0.75), (0.8, 0.55))
SETTLING_S = 2.0
"""Every step settles into a ±2 % band within this time (tuned configs, nominal plant)."""
FINAL_ERROR = 0.01
"""Mean |e| over the last 0.5 s of a 3 s step [fraction of stroke]."""


@pytest.mark.parametrize("start,target", STEPS)
def test_tracks_steps(classic_name: str, start: float, target: float) -> None:
    policy = make_policy(classic_name)
    tr = run_step_test(policy, start, target, hold_s=3.0)
    m = step_response(tr.time_s, tr.position, start, target, band=0.02)
    assert m["settling_time_s"] <= SETTLING_S, m
    assert m["steady_state_error"] <= FINAL_ERROR, m


def test_oracle_tracks_a_step() -> None:
    tr = run_step_test(make_policy("oracle"), 0.2, 0.6, hold_s=1.5)
    m = step_response(tr.time_s, tr.position, 0.2, 0.6, band=0.02)
    assert m["settling_time_s"] <= 1.0, m
    assert m["steady_state_error"] <= 0.01, m


def test_pid_i_part_removes_the_error_p_leaves() -> None:
    """Figure 6.2: a 2 % step, u = 3·0.02 = 6 % cannot open the valve; the I-part can."""
    no_i = IntegralConfig(gain_supply=0.0, gain_exhaust=0.0)
    with_i = IntegralConfig(tolerance=0.005, outer_limit=0.04, gain_supply=20.0, gain_exhaust=20.0)
    p_only = PIDController(PIDConfig(gain_supply=3.0, gain_exhaust=3.0, integral=no_i))
    pid = PIDController(PIDConfig(gain_supply=3.0, gain_exhaust=3.0, integral=with_i))
    m_p = step_response(*_step(p_only), 0.5, 0.52)
    m_pid = step_response(*_step(pid), 0.5, 0.52)
    assert m_p["steady_state_error"] > 0.015  # P alone never opens the valve
    assert m_pid["steady_state_error"] < 0.008  # the I-part grows until it does


def _step(policy: PIDController) -> tuple[np.ndarray, np.ndarray]:
    tr = run_step_test(policy, 0.5, 0.52, hold_s=4.0)
    return tr.time_s, tr.position


def test_predict_single_and_batched(classic_name: str) -> None:
    policy = make_policy(classic_name)
    dim = 6 if classic_name == "resistance_feedforward" else 4
    one = np.zeros(dim, np.float32)
    one[:3] = (0.4, 0.5, 0.1)
    if dim == 6:
        one[4:] = 1.0
    action, state = policy.predict(one)
    assert action.shape == (1,) and action.dtype == np.float32 and state is None
    assert 0.0 < action[0] <= 1.0
    batch = np.stack([one, -one * 0 + one, one])
    batch[1, :3] = (0.6, 0.5, -0.1)
    acts, _ = policy.predict(batch, episode_start=np.array([True, True, True]))
    assert acts.shape == (3, 1)
    assert acts[0, 0] > 0 > acts[1, 0]
    assert acts[0, 0] == pytest.approx(acts[2, 0])


def test_zero_error_gives_zero_duty(classic_name: str) -> None:
    policy = make_policy(classic_name)
    o = np.array([0.5, 0.5, 0.0, 0.0, 1.0, 1.0], np.float32)
    assert policy.predict(o if classic_name == "resistance_feedforward" else o[:4])[0][0] == 0.0


def test_resistance_feedforward_needs_resistance_entries() -> None:
    with pytest.raises(ValueError, match="include_coil_resistance"):
        make_policy("resistance_feedforward").predict(np.array([0.4, 0.5, 0.1, 0.0]))


def test_hot_coil_raises_the_feedforward() -> None:
    policy = make_policy("resistance_feedforward")
    cold = policy.predict(np.array([0.4, 0.5, 0.1, 0.0, 1.0, 1.0]))[0][0]
    hot = policy.predict(np.array([0.4, 0.5, 0.1, 0.0, 1.3, 1.3]))[0][0]
    assert hot > cold


@pytest.mark.parametrize(
    "name,bad",
    [
        ("pid", {"gain_supply": -1.0}),
        ("pid", {"integral": {"outer_limit": 0.001, "tolerance": 0.01}}),
        ("fuzzy_i", {"e_medium": (0.03, 0.02, 0.05)}),
        ("fuzzy_i", {"map_errors": 1}),
        ("fuzzy_i", {"e_range": 0.03, "e_big": (0.04, 0.08)}),  # ePB unreachable in the map
        ("p_feedforward", {"deadband": 2.0}),
        ("gain_scheduled", {"gain_slope_supply": 50.0}),
        ("oracle", {"candidates": (0.5, 1.0)}),
        ("pid", {"no_such_field": 1.0}),
    ],
)
def test_bad_config_raises(name: str, bad: dict) -> None:
    with pytest.raises(ValueError):
        make_config(name, bad)


def test_unknown_controller_lists_valid_names() -> None:
    with pytest.raises(ValueError, match="valid"):
        make_policy("lqr")


def test_every_controller_has_a_name_and_describes_itself() -> None:
    for name in CONTROLLERS:
        d = make_policy(name).describe()
        assert d["controller"] == name and isinstance(d["config"], dict)


def test_episode_start_resets_the_integral() -> None:
    pid = PIDController(PIDConfig(integral=IntegralConfig(gain_supply=50.0, gain_exhaust=50.0)))
    o = np.array([0.50, 0.52, 0.02, 0.0], np.float32)
    for _ in range(20):
        grown = pid.predict(o, episode_start=np.array([False]))[0][0]
    fresh = pid.predict(o, episode_start=np.array([True]))[0][0]
    assert grown > fresh > 0.0
