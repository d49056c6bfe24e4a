"""The step info: every documented key, and a deep copy that is a real deep copy."""

from __future__ import annotations

import copy
import pickle

import numpy as np

from pneumo_env.envs import PneumoActuatorEnv
from pneumo_env.envs.info import StepInfo

KEYS = {"state", "openings", "reward_terms", "duties", "episode_params", "time_s"}


def test_info_keys_and_deepcopy() -> None:
    env = PneumoActuatorEnv(randomization="training")
    _, reset_info = env.reset(seed=0)
    *_, info = env.step(np.array([0.7], np.float32))
    assert set(reset_info) == set(info) == KEYS
    info["terminal_observation"] = np.zeros(4, np.float32)  # what SB3's DummyVecEnv adds
    info["episode"] = {"r": -1.0, "l": 3, "extra": [1, 2]}
    twin = copy.deepcopy([info])[0]
    assert type(twin) is StepInfo and twin.keys() == info.keys()
    for key, value in info.items():
        if isinstance(value, np.ndarray):
            np.testing.assert_array_equal(twin[key], value)
        else:
            assert twin[key] == value
        if not isinstance(value, (int, float)):
            assert twin[key] is not value, key
    assert twin["episode"]["extra"] is not info["episode"]["extra"]
    twin["state"]["piston_position_m"] = -1.0
    assert info["state"]["piston_position_m"] != -1.0


def test_info_pickles_and_is_a_dict() -> None:
    env = PneumoActuatorEnv()
    _, info = env.reset(seed=0)
    back = pickle.loads(pickle.dumps(info))
    assert isinstance(back, dict) and type(back) is StepInfo and back == info
