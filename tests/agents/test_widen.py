"""Widening a saved agent onto an observation with new trailing entries (agents/widen.py)."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
import torch

import pneumo_env  # noqa: F401  (registers the IDs)
from agents.features import features_policy_kwargs
from agents.widen import widened_model
from pneumo_env.envs.observation import ObservationLayout

ENV = "PneumoActuatorRandomized-v1"
OLD = {"history": 3, "include_coil_resistance": True}
NEW = {**OLD, "reference_history": 4}


def _saved(tmp_path, features: bool):
    from stable_baselines3 import PPO

    pk = {"net_arch": [16, 16]}
    if features:
        pk |= features_policy_kwargs({"error_gain": 300.0, "velocity_gain": 300.0}, OLD)
    model = PPO("MlpPolicy", gym.make(ENV, **OLD), policy_kwargs=pk, seed=3, device="cpu")
    with torch.no_grad():  # weights away from SB3's orthogonal init, biases non-zero
        for p in model.policy.parameters():
            p.add_(0.1 * torch.randn_like(p))
    path = tmp_path / "model.zip"
    model.save(path)
    return PPO, model, path


@pytest.mark.parametrize("features", [True, False])
def test_widened_model_computes_the_saved_policy_and_value(tmp_path, features):
    """Actions (mean), log-std and values of the widened model on random observations of the
    new space equal the saved model's on their first entries, whatever the new entries hold
    (tolerance 1e-6: float32 sums over more, zero-weighted inputs)."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    ppo, old, path = _saved(tmp_path, features)
    venv = DummyVecEnv([lambda: gym.make(ENV, **NEW)])
    refs = ObservationLayout.from_env_kwargs(NEW).reference_history_slice
    new = widened_model(
        str(path), ppo, venv, reference_history=list(range(refs.start, refs.stop)), seed=0,
        device="cpu",
    )  # fmt: skip
    space = venv.observation_space
    obs = np.random.default_rng(0).uniform(space.low, space.high, (256, space.shape[0]))
    obs = obs.astype(np.float32)
    size = old.observation_space.shape[0]
    with torch.no_grad():
        for a, b in (
            (new.policy.predict_values(torch.as_tensor(obs)), old.policy.predict_values(
                torch.as_tensor(obs[:, :size]))),
            (new.policy.get_distribution(torch.as_tensor(obs)).distribution.mean,
             old.policy.get_distribution(torch.as_tensor(obs[:, :size])).distribution.mean),
        ):  # fmt: skip
            np.testing.assert_allclose(a.numpy(), b.numpy(), rtol=0, atol=1e-6)
    assert torch.equal(new.policy.log_std, old.policy.log_std)
    if features:  # the new features exist (h_r reference differences), with zero weights
        fx = new.policy.features_extractor
        assert fx.features_dim == old.policy.features_extractor.features_dim + 4 + 4
    else:
        assert new.policy.features_dim == old.policy.features_dim + 4
    # the weights reading the new raw entries start at zero, and they are trainable: a loss on
    # the output gives them a gradient, so training can learn to use the new inputs
    first = new.policy.mlp_extractor.policy_net[0].weight
    assert torch.all(first[:, size : size + 4] == 0)
    mean = new.policy.get_distribution(torch.as_tensor(obs)).distribution.mean
    mean.sum().backward()
    assert first.grad is not None and torch.any(first.grad[:, size : size + 4] != 0)


def test_widening_onto_an_observation_that_does_not_extend_the_saved_one_is_refused(tmp_path):
    from stable_baselines3.common.vec_env import DummyVecEnv

    ppo, _, path = _saved(tmp_path, True)
    smaller = DummyVecEnv([lambda: gym.make(ENV, history=2, include_coil_resistance=True)])
    with pytest.raises(ValueError, match=r"observation \(10 entries\) does not extend .*\(12\)"):
        widened_model(str(path), ppo, smaller, seed=0, device="cpu")
