"""The SB3 adapter of the native vector env equals DummyVecEnv and trains PPO."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from agents.vec_env import NativeVecEnv


def _dummy(env_id: str, n: int, kwargs: dict):
    from stable_baselines3.common.vec_env import DummyVecEnv

    return DummyVecEnv([lambda: gym.make(env_id, **kwargs) for _ in range(n)])


@pytest.mark.parametrize("kwargs", [{}, {"history": 2, "include_coil_resistance": True}])
def test_native_vec_env_equals_dummy_vec_env(kwargs: dict) -> None:
    env_id, n = "PneumoActuatorRandomized-v1", 3
    native = NativeVecEnv(env_id, n, {**kwargs, "max_episode_steps": 7})
    dummy = _dummy(env_id, n, {**kwargs, "max_episode_steps": 7})
    native.seed(11)
    dummy.seed(11)
    np.testing.assert_array_equal(native.reset(), dummy.reset())
    rng = np.random.default_rng(2)
    dones_seen = 0
    for _ in range(16):
        a = rng.uniform(-1, 1, (n, 1)).astype(np.float32)
        o1, r1, d1, i1 = native.step(a)
        o2, r2, d2, i2 = dummy.step(a)
        np.testing.assert_array_equal(o1, o2)
        np.testing.assert_array_equal(r1, r2)
        np.testing.assert_array_equal(d1, d2)
        for x, y in zip(i1, i2, strict=True):
            assert x["TimeLimit.truncated"] == y["TimeLimit.truncated"]
            if "terminal_observation" in y:
                np.testing.assert_array_equal(x["terminal_observation"], y["terminal_observation"])
                dones_seen += 1
            else:
                assert "terminal_observation" not in x
    assert dones_seen >= 3


def test_sb3_api_and_short_ppo_run() -> None:
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_checker import check_env
    from stable_baselines3.common.vec_env import VecMonitor

    vec = VecMonitor(NativeVecEnv("PneumoActuator-v1", 4, {"max_episode_steps": 50}))
    assert vec.num_envs == 4 and vec.get_attr("num_envs") == [4] * 4
    assert vec.env_is_wrapped(gym.Wrapper) == [False] * 4
    check_env(gym.make("PneumoActuator-v1"))  # the sub-env itself
    model = PPO("MlpPolicy", vec, n_steps=64, batch_size=64, n_epochs=1, seed=0, device="cpu")
    model.learn(256)
    assert len(model.ep_info_buffer) >= 4  # VecMonitor saw whole episodes (50 steps each)
    obs = vec.reset()
    action, _ = model.predict(obs, deterministic=True)
    assert action.shape == (4, 1)
