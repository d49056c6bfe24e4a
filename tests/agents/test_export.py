"""The exported MLP actor equals SB3's deterministic predict and is batch-size independent."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from agents.export import actor_from_sb3

ROOT = Path(__file__).resolve().parents[2]


def _observations(space, n: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.uniform(space.low, space.high, (n, *space.shape)).astype(np.float32)


@pytest.mark.parametrize(("algo", "run"), [("PPO", "ppo_randomized"), ("SAC", "sac_randomized")])
def test_exported_actor_equals_sb3_predict(algo: str, run: str) -> None:
    import stable_baselines3 as sb3

    model = getattr(sb3, algo).load(ROOT / "runs" / run / "model.zip", device="cpu")
    actor = actor_from_sb3(model)
    obs = _observations(model.observation_space, 4000)
    expected, _ = model.predict(obs, deterministic=True)
    got, _ = actor.predict(obs)
    assert got.dtype == np.float32 and got.shape == expected.shape
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-5)


def test_batched_equals_row_by_row_bit_for_bit() -> None:
    from stable_baselines3 import PPO

    model = PPO.load(ROOT / "runs" / "ppo_randomized" / "model.zip", device="cpu")
    actor = actor_from_sb3(model)
    obs = _observations(model.observation_space, 257, seed=1)
    batched, _ = actor.predict(obs)
    single = np.stack([actor.predict(o)[0] for o in obs])
    np.testing.assert_array_equal(batched, single)
    np.testing.assert_array_equal(actor.predict(obs[:64])[0], batched[:64])


def test_vecnormalize_statistics_are_applied() -> None:
    from types import SimpleNamespace

    from stable_baselines3 import PPO

    model = PPO.load(ROOT / "runs" / "ppo_randomized" / "model.zip", device="cpu")
    d = model.observation_space.shape[0]
    rms = SimpleNamespace(mean=np.full(d, 0.1), var=np.full(d, 4.0))
    vn = SimpleNamespace(norm_obs=True, obs_rms=rms, clip_obs=5.0, epsilon=1e-8)
    actor = actor_from_sb3(model, vn)
    obs = _observations(model.observation_space, 50, seed=2)
    z = np.clip((obs - 0.1) / np.sqrt(4.0 + 1e-8), -5.0, 5.0).astype(np.float32)
    np.testing.assert_allclose(actor.predict(obs)[0], model.predict(z, deterministic=True)[0],
                               atol=1e-5)  # fmt: skip


@pytest.mark.parametrize(("algo", "run"), [("PPO", "ppo_randomized"), ("SAC", "sac_randomized")])
def test_onnx_export_agrees_with_the_original(algo: str, run: str, tmp_path) -> None:
    """ECU deployment: the ONNX graph (run by onnxruntime) equals SB3's deterministic predict
    to 1e-5 on a few thousand observations, with and without observation normalisation."""
    ort = pytest.importorskip("onnxruntime")
    from types import SimpleNamespace

    import stable_baselines3 as sb3

    from agents.export import to_onnx

    model = getattr(sb3, algo).load(ROOT / "runs" / run / "model.zip", device="cpu")
    obs = _observations(model.observation_space, 3000, seed=4)
    d = obs.shape[1]
    rms = SimpleNamespace(mean=np.linspace(0, 0.2, d), var=np.linspace(1, 3, d))
    vn = SimpleNamespace(norm_obs=True, obs_rms=rms, clip_obs=10.0, epsilon=1e-8)
    for vecnorm in (None, vn):
        actor = actor_from_sb3(model, vecnorm)
        path = to_onnx(actor, tmp_path / f"{run}.onnx")
        session = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
        got = session.run(["action"], {"observation": obs})[0]
        x = obs if vecnorm is None else actor.normalize(obs.astype(np.float64)).astype(np.float32)
        expected, _ = model.predict(x, deterministic=True)
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-5)


@pytest.mark.parametrize("name", __import__("agents.catalog").catalog.shipped_names())
def test_every_shipped_agent_exports_to_onnx_within_1e5(name: str, tmp_path) -> None:
    """Each shipped agent's deterministic policy (the network; a residual agent's base
    controller stays classic code) as ONNX agrees with SB3's predict to 1e-5 on 3000
    observations drawn from its observation space."""
    ort = pytest.importorskip("onnxruntime")

    from agents.catalog import locate
    from agents.export import to_onnx
    from agents.policy import load_model

    model = load_model(locate(name))
    path = to_onnx(actor_from_sb3(model), tmp_path / f"{name}.onnx")
    session = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    obs = _observations(model.observation_space, 3000, seed=5)
    expected, _ = model.predict(obs, deterministic=True)
    got = session.run(["action"], {"observation": obs})[0]
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-5)
