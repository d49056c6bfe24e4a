"""Seed ensembles merged into one network (agents/ensemble.py)."""

import json

import gymnasium as gym
import numpy as np
import pytest
import torch
import yaml

import pneumo_env  # noqa: F401  (registers the IDs)
from agents.ensemble import merge_ppo, write_ensemble
from agents.features import features_policy_kwargs
from pneumo_env.envs.observation import ObservationLayout
from pneumo_env.errors import UserError

KW = {"history": 3, "include_coil_resistance": True}
ENV = "PneumoActuatorRandomized-v1"


def _member(seed: int, net_arch=(32, 32), gain: float = 100.0, head_scale: float = 1.0):
    from stable_baselines3 import PPO

    env = gym.make(ENV, **KW)
    pk = {"net_arch": list(net_arch), **features_policy_kwargs({"error_gain": gain}, KW)}
    model = PPO("MlpPolicy", env, seed=seed, device="cpu", policy_kwargs=pk)
    with torch.no_grad():  # SB3 initialises the head at gain 0.01: make the actions span the bounds
        model.policy.action_net.weight.mul_(100.0 * head_scale)
        model.policy.action_net.bias.fill_(0.3 * (seed % 3 - 1))
    return model


def _observations(n: int = 2000) -> np.ndarray:
    """Observations near the reference (errors 0-3 % of stroke), as the agents see them."""
    space = gym.make(ENV, **KW).observation_space
    space.seed(0)
    layout = ObservationLayout.from_env_kwargs(KW)
    rng = np.random.default_rng(0)
    obs = np.stack([space.sample() for _ in range(n)])
    y = rng.uniform(0.0, 1.0, n)
    obs[:, layout.position] = y
    obs[:, layout.reference] = y + rng.normal(0.0, 0.01, n)
    for j in range(layout.position_history.start, layout.position_history.stop):
        obs[:, j] = y + rng.normal(0.0, 0.01, n)
    return obs.astype(np.float32)


def _means(models, obs):
    with torch.no_grad():
        x = torch.as_tensor(obs)
        mu = [m.policy.get_distribution(x).distribution.mean.numpy() for m in models]
        v = [m.policy.predict_values(x).numpy() for m in models]
    return np.mean(mu, axis=0), np.mean(v, axis=0)


def test_merged_action_is_the_clipped_mean_of_the_members_and_exports(tmp_path):
    """Three members, one with a head 5x as large (its means leave [-1, 1] often): the merged
    model's deterministic action equals clip(mean of the members' means, -1, 1) to 1e-6 and
    its value the members' mean value to 1e-5, on 2000 observations of which a share is
    clipped; the exported numba actor and ONNX graph agree with it to 1e-5."""
    from agents.export import actor_from_sb3, to_onnx

    models = [_member(1), _member(2), _member(3, head_scale=5.0)]
    obs = _observations()
    mu, value = _means(models, obs)
    want = np.clip(mu, -1.0, 1.0)
    assert 0.05 < np.mean(np.abs(mu) > 1.0) < 0.95  # both branches of the clip are exercised
    assert np.ptp(want) > 0.5
    merged = merge_ppo(models)
    assert merged.policy.mlp_extractor.policy_net[0].out_features == 3 * 32
    got = merged.predict(obs, deterministic=True)[0]
    np.testing.assert_allclose(got, want, atol=1e-6)
    with torch.no_grad():
        v = merged.policy.predict_values(torch.as_tensor(obs)).numpy()
    np.testing.assert_allclose(v, value, atol=1e-5)
    fresh = [_member(1), _member(2), _member(3, head_scale=5.0)]
    for m, before in zip(models, fresh, strict=True):  # merging leaves the members unchanged
        np.testing.assert_array_equal(
            m.predict(obs[:50], deterministic=True)[0],
            before.predict(obs[:50], deterministic=True)[0],
        )
    actor = actor_from_sb3(merged)
    np.testing.assert_allclose(actor.predict(obs)[0], want, atol=1e-5)
    ort = pytest.importorskip("onnxruntime")
    session = ort.InferenceSession(str(to_onnx(actor, tmp_path / "e.onnx")))
    onnx_out = session.run(None, {"observation": obs})[0]
    np.testing.assert_allclose(onnx_out, want, atol=1e-5)


def _run_folder(path, model):
    path.mkdir()
    model.save(path / "model.zip")
    cfg = {"name": path.name, "algo": "ppo", "env_id": ENV, "env_kwargs": KW,
           "eval_env_kwargs": KW, "policy_kwargs": {"net_arch": [32, 32]}}  # fmt: skip
    (path / "config.yaml").write_text(yaml.safe_dump(cfg))
    return path


def test_written_ensemble_loads_as_an_agent_and_records_its_members(tmp_path):
    """write_ensemble's run folder loads through the harness's resolver (agent:PATH, via
    the exported actor) with the members' clipped mean action (1e-5); the config keeps
    member 0's env options, the merged net_arch and each member's SHA-256."""
    import hashlib

    from pneumo_env.policies import make_policy

    models = [_member(4), _member(5)]
    runs = [_run_folder(tmp_path / f"m{k}", m) for k, m in enumerate(models)]
    out = write_ensemble(runs, tmp_path / "ens", argv=["--members", "m0", "m1"])
    cfg = yaml.safe_load((out / "config.yaml").read_text())
    assert cfg["name"] == "ens" and cfg["eval_env_kwargs"] == KW
    assert cfg["policy_kwargs"]["net_arch"] == {"pi": [64, 64], "vf": [64, 64]}
    shas = [hashlib.sha256((r / "model.zip").read_bytes()).hexdigest() for r in runs]
    assert [m["model_sha256"] for m in cfg["ensemble"]["members"]] == shas
    assert (out / "ensemble.json").is_file()
    policy = make_policy(f"agent:{out}")
    assert policy.env_kwargs == KW
    obs = _observations(500)
    want = np.clip(_means(models, obs)[0], -1.0, 1.0)
    np.testing.assert_allclose(policy.predict(obs)[0], want, atol=1e-5)


def test_a_merged_ensemble_ships_and_replays_its_golden_record(tmp_path):
    """agents.shipping ships a merged ensemble like any run folder: its frozen config keeps the
    ensemble record, and a reload reproduces the golden evaluation exactly."""
    from agents import shipping
    from agents.policy import SB3Policy

    runs = [_run_folder(tmp_path / f"m{k}", _member(6 + k)) for k in range(2)]
    out = write_ensemble(runs, tmp_path / "ens")
    shipped = shipping.ship(out, tmp_path / "shipped", name="ens2")
    frozen = yaml.safe_load((shipped / "config.yaml").read_text())
    assert len(frozen["ensemble"]["members"]) == 2
    golden = json.loads((shipped / "golden.json").read_text())
    shipping.compare_golden(SB3Policy(shipped), golden)


def test_members_that_cannot_be_merged_are_errors_naming_the_difference(tmp_path):
    from stable_baselines3 import SAC

    a = _member(1)
    with pytest.raises(ValueError, match="at least 2 members, got 1"):
        merge_ppo([a])
    with pytest.raises(ValueError, match=r"member 1 differs from member 0 in actor_layers"):
        merge_ppo([a, _member(2, net_arch=(16, 16))])
    with pytest.raises(ValueError, match="member 1 differs from member 0 in features_extractor"):
        merge_ppo([a, _member(2, gain=300.0)])
    sac = SAC("MlpPolicy", gym.make(ENV, **KW), device="cpu", seed=0)
    with pytest.raises(ValueError, match="member 1 is SAC with SACPolicy; only PPO"):
        merge_ppo([a, sac])
    runs = [_run_folder(tmp_path / "m0", a)]
    with pytest.raises(UserError, match=r"ensemble member .*missing: no model\.zip"):
        write_ensemble([runs[0], tmp_path / "missing"], tmp_path / "out")
    with pytest.raises(UserError, match="repeat a run"):
        write_ensemble([runs[0], runs[0]], tmp_path / "out")
