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


def _grouped(kwargs_a: dict, kwargs_b: dict, n_a: int, n_b: int):
    from agents.vec_env import GroupedVecEnv

    env_id = "PneumoActuatorRandomized-v1"
    return GroupedVecEnv([NativeVecEnv(env_id, n_a, kwargs_a), NativeVecEnv(env_id, n_b, kwargs_b)])


def test_grouped_vec_env_steps_each_group_as_its_own_native_env() -> None:
    """Group j of a GroupedVecEnv seeded s is the NativeVecEnv of its options seeded s + offset,
    bit for bit, across episode ends; a group differing only in its opening weight has the same
    trajectories and rewards lower by (w_b - w_a) per opening."""
    env_id, short = "PneumoActuatorRandomized-v1", {"max_episode_steps": 7}
    sines = {**short, "reference": {"type": "family_mixture", "names": ["sine"]}}
    dear = {**sines, "opening_weight": 1.0}
    grouped = _grouped(short, dear, 2, 2)
    alone = [NativeVecEnv(env_id, 2, short), NativeVecEnv(env_id, 2, dear)]
    cheap = NativeVecEnv(env_id, 2, sines)  # group 1 with the default opening weight (0.05)
    grouped.seed(11)
    for env, seed in zip((*alone, cheap), (11, 13, 13), strict=True):
        env.seed(seed)
    first = grouped.reset()
    np.testing.assert_array_equal(first, np.concatenate([alone[0].reset(), alone[1].reset()]))
    np.testing.assert_array_equal(first[2:], cheap.reset())
    rng = np.random.default_rng(5)
    dones_seen, openings_seen = 0, 0
    for _ in range(16):
        a = rng.uniform(-1, 1, (4, 1)).astype(np.float32)
        obs, rew, done, infos = grouped.step(a)
        parts = [alone[0].step(a[:2]), alone[1].step(a[2:])]
        np.testing.assert_array_equal(obs, np.concatenate([p[0] for p in parts]))
        np.testing.assert_array_equal(rew, np.concatenate([p[1] for p in parts]))
        np.testing.assert_array_equal(done, np.concatenate([p[2] for p in parts]))
        assert [("terminal_observation" in i) for i in infos] == done.tolist()
        dones_seen += int(done.sum())
        o_c, r_c, _, _ = cheap.step(a[2:])
        np.testing.assert_array_equal(obs[2:], o_c)
        # the info of a step that ends an episode is the next episode's (SAME_STEP autoreset)
        going = ~done[2:]
        opened = cheap.last_info["openings"]["supply"] + cheap.last_info["openings"]["exhaust"]
        openings_seen += int(opened[going].sum())
        np.testing.assert_allclose(
            rew[2:][going], (r_c - (1.0 - 0.05) * opened)[going], rtol=0, atol=1e-5
        )
    assert dones_seen >= 4 and openings_seen >= 4  # both effects were exercised


def test_grouped_vec_env_attributes_and_errors() -> None:
    grouped = _grouped({"history": 2}, {"history": 2, "opening_weight": 1.0}, 1, 2)
    assert grouped.num_envs == 3 and grouped.get_attr("num_envs") == [1, 2, 2]
    assert grouped.get_attr("num_envs", indices=[0, 2]) == [1, 2]
    assert grouped.env_is_wrapped(gym.Wrapper) == [False] * 3
    with pytest.raises(AttributeError, match="cannot set"):
        grouped.set_attr("x", 1)
    with pytest.raises(ValueError, match=r"group 1's observation_space"):
        _grouped({"history": 2}, {"history": 3}, 1, 1)
