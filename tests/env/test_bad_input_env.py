"""Bad input to the env and the vector env: a table of inputs and the error each must give.

Every row names the exception type and a fragment of its message (the field, the value or
the allowed range); nothing may be accepted silently or turn into a NaN.
"""

from __future__ import annotations

import numpy as np
import pytest

from pneumo_env.envs import PneumoActuatorEnv
from pneumo_env.envs.vector import PneumoActuatorVectorEnv

KWARGS = [
    ({"include_coil_resistance": "no"}, TypeError, "include_coil_resistance='no' must be a bool"),
    ({"privileged": "False"}, TypeError, "privileged='False' must be a bool"),
    ({"squared_error": 1}, TypeError, "squared_error=1 must be a bool"),
    ({"history": 2.0}, TypeError, "history=2.0 must be an int"),
    ({"history": "4"}, TypeError, "history='4' must be an int"),
    ({"history": -1}, ValueError, r"history=-1 is outside the allowed range \[0, 1000\]"),
    ({"history": 10**6}, ValueError, r"outside the allowed range \[0, 1000\]"),
    ({"episode_steps": 0}, ValueError, "episode_steps=0 is outside"),
    ({"episode_steps": 10**9}, ValueError, r"episode_steps=1000000000 is outside .*4320000"),
    ({"episode_steps": 500.0}, TypeError, "episode_steps=500.0 must be an int"),
    ({"sensor_noise_std": float("nan")}, ValueError, "sensor_noise_std=nan is outside"),
    ({"sensor_noise_std": "0.1"}, TypeError, "sensor_noise_std='0.1' must be a number"),
    ({"quantization_step": -0.1}, ValueError, "quantization_step=-0.1 is outside"),
    ({"opening_weight": float("inf")}, ValueError, "opening_weight=inf is outside"),
    ({"opening_weight": -1.0}, ValueError, "opening_weight=-1.0 is outside"),
    ({"initial_position": 0.5}, TypeError, "initial_position=0.5 must be a .low, high. pair"),
    ({"initial_position": (0.2, 1.5)}, ValueError, r"initial_position\[1\]=1.5 is outside"),
    ({"initial_position": (0.8, 0.2)}, ValueError, "needs low <= high"),
    ({"action_mode": "fancy"}, ValueError, "action_mode='fancy' must be one of"),
    ({"params": "v9"}, ValueError, "v9"),
    ({"params": 3}, TypeError, "params=3 must be a PlantParams"),
    ({"render_mode": "ascii"}, ValueError, "render_mode='ascii'"),
    ({"not_an_option": 1}, TypeError, "not_an_option"),
]


@pytest.mark.parametrize(("kwargs", "kind", "message"), KWARGS)
def test_bad_env_kwargs(kwargs: dict, kind: type, message: str) -> None:
    with pytest.raises(kind, match=message):
        PneumoActuatorEnv(**kwargs)
    if "render_mode" not in kwargs:
        with pytest.raises(kind, match=message):
            PneumoActuatorVectorEnv(2, **kwargs)


def test_numpy_integers_and_bools_are_accepted() -> None:
    env = PneumoActuatorEnv(
        history=np.int64(4), privileged=np.bool_(True), episode_steps=np.int32(9)
    )
    assert env.observation_layout.history == 4 and env.observation_layout.privileged


ACTIONS = [
    ("0.5", TypeError, "must be an array of shape"),
    (True, TypeError, "must be an array of shape"),
    (None, TypeError, "must be an array of shape"),
    (np.float32(0.5), ValueError, r"shape \(\) does not match the action space \(1,\)"),
    (np.zeros((1, 1), np.float32), ValueError, r"shape \(1, 1\) does not match"),
    (np.zeros(2, np.float32), ValueError, r"shape \(2,\) does not match"),
    (np.array([np.nan], np.float32), ValueError, "contains NaN"),
    (np.array([True]), TypeError, "must be an array of shape"),
    (np.array(["a"]), TypeError, "must be an array of shape"),
]


@pytest.mark.parametrize(("action", "kind", "message"), ACTIONS)
def test_bad_actions(action: object, kind: type, message: str) -> None:
    env = PneumoActuatorEnv()
    env.reset(seed=0)
    with pytest.raises(kind, match=message):
        env.step(action)
    # the env is unharmed: a good action still steps
    obs, reward, *_ = env.step(np.array([0.3], np.float32))
    assert np.all(np.isfinite(obs)) and np.isfinite(reward)


def test_out_of_range_actions_are_clipped_not_rejected() -> None:
    a, b = PneumoActuatorEnv(), PneumoActuatorEnv()
    a.reset(seed=3)
    b.reset(seed=3)
    np.testing.assert_array_equal(
        a.step(np.array([7.0], np.float32))[0], b.step(np.array([1.0], np.float32))[0]
    )


def test_bad_reset_options() -> None:
    env = PneumoActuatorEnv()
    with pytest.raises(ValueError, match="unknown reset option"):
        env.reset(options={"bogus": 1})
    with pytest.raises(ValueError, match="initial_position=1.5 is outside"):
        env.reset(options={"initial_position": 1.5})
    with pytest.raises(ValueError, match="'reference' must be a non-empty array in"):
        env.reset(options={"reference": [0.5, 1.2]})
