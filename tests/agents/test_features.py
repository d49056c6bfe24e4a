"""Magnified-error inputs of the policy network (agents/features.py)."""

import gymnasium as gym
import numpy as np
import pytest
import torch

import pneumo_env  # noqa: F401  (registers the IDs)
from agents.features import ErrorFeatures, FeatureConfig, features_policy_kwargs
from pneumo_env.envs.observation import ObservationLayout

KW = {"history": 3, "include_coil_resistance": True}


def _extractor(**gains) -> tuple[ErrorFeatures, ObservationLayout, gym.spaces.Box]:
    env = gym.make("PneumoActuatorRandomized-v1", **KW)
    pk = features_policy_kwargs(gains or {"error_gain": 100.0, "velocity_gain": 50.0}, KW)
    ext = pk["features_extractor_class"](env.observation_space, **pk["features_extractor_kwargs"])
    return ext, ObservationLayout.from_env_kwargs(KW), env.observation_space


def test_features_are_the_magnified_errors_and_position_differences():
    """r = 0.50, y_t = 0.49, history 0.48, 0.47, 0.47: the errors 1, 2, 3, 3 % of stroke read
    tanh(100 e) = tanh(1), tanh(2), tanh(3), tanh(3); the differences 1, 1, 0 % read
    tanh(50 · 0.01) = tanh(0.5), tanh(0.5), 0; the raw observation comes first, unchanged.
    Tolerance 1e-6 (float32)."""
    ext, layout, space = _extractor()
    obs = np.zeros(space.shape, np.float32)
    obs[layout.position], obs[layout.reference] = 0.49, 0.50
    obs[layout.position_history] = [0.48, 0.47, 0.47]
    out = ext(torch.as_tensor(obs[None])).numpy()[0]
    assert ext.features_dim == layout.size + 4 + 3 == out.size
    np.testing.assert_array_equal(out[: layout.size], obs)
    expected = np.tanh([1.0, 2.0, 3.0, 3.0, 0.5, 0.5, 0.0])
    np.testing.assert_allclose(out[layout.size :], expected, atol=1e-6)


def test_without_history_only_the_present_error_is_added():
    env = gym.make("PneumoActuatorRandomized-v1")
    pk = features_policy_kwargs({}, {})
    ext = pk["features_extractor_class"](env.observation_space, **pk["features_extractor_kwargs"])
    assert ext.features_dim == env.observation_space.shape[0] + 1


def test_bad_gains_and_unknown_keys_are_errors_naming_the_field():
    with pytest.raises(ValueError, match=r"FeatureConfig\.error_gain=0"):
        FeatureConfig.from_dict({"error_gain": 0.0})
    with pytest.raises(ValueError, match="velocity_gain"):
        FeatureConfig.from_dict({"velocity_gain": -1.0})
    with pytest.raises(ValueError, match="bogus"):
        FeatureConfig.from_dict({"bogus": 1.0})


def test_exported_actor_and_onnx_agree_with_the_policy_to_1e5(tmp_path):
    """The numba actor and the ONNX graph (onnxruntime) include the features: on 2000
    observations near the reference (errors of 0-3 % of stroke, where the tanh is not
    saturated) their actions equal SB3's deterministic predict to 1e-5; the saved zip
    reloads with the extractor."""
    from stable_baselines3 import PPO

    from agents.export import actor_from_sb3, to_onnx

    env = gym.make("PneumoActuatorRandomized-v1", **KW)
    pk = {"net_arch": [32, 32], **features_policy_kwargs({"error_gain": 100.0}, KW)}
    model = PPO("MlpPolicy", env, seed=0, device="cpu", policy_kwargs=pk)
    layout = ObservationLayout.from_env_kwargs(KW)
    rng = np.random.default_rng(0)
    env.observation_space.seed(0)
    obs = np.stack([env.observation_space.sample() for _ in range(2000)])
    y = rng.uniform(0.0, 1.0, 2000)
    obs[:, layout.position] = y
    obs[:, layout.reference] = y + rng.normal(0.0, 0.01, 2000)
    for j in range(layout.position_history.start, layout.position_history.stop):
        obs[:, j] = y + rng.normal(0.0, 0.01, 2000)
    want = model.predict(obs, deterministic=True)[0]
    assert np.ptp(want) > 1e-3  # the check is not on a constant
    actor = actor_from_sb3(model)
    np.testing.assert_allclose(actor.predict(obs)[0], want, atol=1e-5)
    ort = pytest.importorskip("onnxruntime")
    session = ort.InferenceSession(str(to_onnx(actor, tmp_path / "a.onnx")))
    got = session.run(None, {"observation": obs.astype(np.float32)})[0]
    np.testing.assert_allclose(got, want, atol=1e-5)
    model.save(tmp_path / "m.zip")
    again = PPO.load(tmp_path / "m.zip", device="cpu")
    assert isinstance(again.policy.features_extractor, ErrorFeatures)
    np.testing.assert_array_equal(again.predict(obs, deterministic=True)[0], want)


def test_reference_history_adds_the_magnified_reference_differences():
    """With reference_history 2: r_t = 0.50, r_{t-1} = 0.49, r_{t-2} = 0.49 read
    tanh(50 · 0.01) and 0 after the error and position features (gain g_v); 1e-6."""
    kw = {**KW, "reference_history": 2}
    env = gym.make("PneumoActuatorRandomized-v1", **kw)
    pk = features_policy_kwargs({"error_gain": 100.0, "velocity_gain": 50.0}, kw)
    layout = ObservationLayout.from_env_kwargs(kw)
    assert pk["features_extractor_kwargs"]["reference_history"] == [
        layout.size - 2,
        layout.size - 1,
    ]
    ext = pk["features_extractor_class"](env.observation_space, **pk["features_extractor_kwargs"])
    obs = np.zeros(env.observation_space.shape, np.float32)
    obs[layout.position], obs[layout.reference] = 0.49, 0.50
    obs[layout.position_history] = [0.48, 0.47, 0.47]
    obs[layout.reference_history_slice] = [0.49, 0.49]
    out = ext(torch.as_tensor(obs[None])).numpy()[0]
    assert out.size == layout.size + 4 + 3 + 2
    expected = np.tanh([1.0, 2.0, 3.0, 3.0, 0.5, 0.5, 0.0, 0.5, 0.0])
    np.testing.assert_allclose(out[layout.size :], expected, atol=1e-6)
    # without the option the extractor is the one saved before it existed
    assert "reference_history" not in features_policy_kwargs({}, KW)["features_extractor_kwargs"]


def test_privileged_states_add_the_true_error_and_the_velocity():
    """With privileged states (a diagnostic student): r = 0.50, true position 0.49, velocity
    0.002 stroke/period read tanh(100 · 0.01) and tanh(50 · 0.002) as the last two features."""
    kw = {**KW, "privileged": True}
    env = gym.make("PneumoActuatorRandomized-v1", **kw)
    pk = features_policy_kwargs({"error_gain": 100.0, "velocity_gain": 50.0}, kw)
    layout = ObservationLayout.from_env_kwargs(kw)
    ext = pk["features_extractor_class"](env.observation_space, **pk["features_extractor_kwargs"])
    obs = np.zeros(env.observation_space.shape, np.float32)
    obs[layout.reference] = 0.50
    start = layout.privileged_states.start
    obs[start + 1], obs[start + 2] = 0.49, 0.002
    out = ext(torch.as_tensor(obs[None])).numpy()[0]
    assert out.size == layout.size + 4 + 3 + 2
    np.testing.assert_allclose(out[-2:], np.tanh([1.0, 0.1]), atol=1e-6)
