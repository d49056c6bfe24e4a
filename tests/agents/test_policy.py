"""Loading a trained agent: everything it was trained with, or a one-line error naming the file."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("stable_baselines3")

from agents import catalog  # noqa: E402
from agents.policy import SB3Policy  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def sac_run(tmp_path: Path) -> Path:
    """A run folder (model.zip + config.yaml) holding the shipped SAC agent."""
    run = tmp_path / "sac_run"
    run.mkdir()
    src = Path(str(catalog.shipped_root())) / "v1_sac_scratch"
    for f in (catalog.MODEL, catalog.CONFIG):
        shutil.copyfile(src / f, run / f)
    return run


def _edit_config(run: Path, **changes) -> None:
    cfg = yaml.safe_load((run / catalog.CONFIG).read_text())
    (run / catalog.CONFIG).write_text(yaml.safe_dump({**cfg, **changes}))


def test_a_sac_model_whose_config_says_ppo_is_refused_naming_the_file(sac_run):
    SB3Policy(sac_run)  # loads as it is
    _edit_config(sac_run, algo="ppo")
    with pytest.raises(ValueError, match=r"sac_run/model\.zip holds a SAC model but its config"):
        SB3Policy(sac_run)


def test_a_corrupt_model_is_a_value_error_naming_the_file(sac_run):
    (sac_run / catalog.MODEL).write_bytes(b"not a zip at all")
    with pytest.raises(ValueError, match=r"sac_run/model\.zip: not a stable-baselines3 model"):
        SB3Policy(sac_run)


def test_missing_files_are_file_not_found_errors_naming_them(sac_run):
    (sac_run / catalog.CONFIG).unlink()
    with pytest.raises(FileNotFoundError, match=r"sac_run/config\.yaml"):
        SB3Policy(sac_run)
    with pytest.raises(FileNotFoundError, match=r"sac_run/best_model\.zip"):
        SB3Policy(sac_run / "best_model.zip")
    (sac_run / catalog.MODEL).unlink()
    with pytest.raises(FileNotFoundError, match=r"sac_run/model\.zip"):
        SB3Policy(sac_run)


def test_normalisation_statistics_and_config_must_agree(sac_run):
    _edit_config(sac_run, normalize_obs=True)
    with pytest.raises(ValueError, match=r"vecnormalize\.pkl not found, but the config says"):
        SB3Policy(sac_run)
    _edit_config(sac_run, normalize_obs=False)
    (sac_run / catalog.VECNORMALIZE).write_bytes(b"junk")
    with pytest.raises(ValueError, match=r"vecnormalize\.pkl exists, but the config says"):
        SB3Policy(sac_run)
    _edit_config(sac_run, normalize_obs=True)
    with pytest.raises(ValueError, match=r"vecnormalize\.pkl: not a VecNormalize pickle"):
        SB3Policy(sac_run)


def test_the_cli_turns_a_bad_agent_into_one_line(sac_run, tmp_path, capsys):
    from pneumo_env.evaluation.thesis_cli import main

    _edit_config(sac_run, algo="ppo")
    out = ["--scenarios", "driving", "--duration", "1", "--out", str(tmp_path / "ev")]
    for spec, message in (
        (f"agent:{sac_run}", r"agent:.*holds a SAC model but its config says algo='ppo'"),
        ("agent:no_such_agent", r"no shipped agent named 'no_such_agent'"),
    ):
        assert main(["--policies", spec, *out]) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and re.search(message, err), err
        assert err.startswith("pneumo-env thesis: error:") and "Traceback" not in err
    assert not (tmp_path / "ev").exists()  # nothing written for a command that failed


SHORT_PPO = [
    "total_timesteps=1024",
    "n_envs=2",
    "eval_every=1024",
    "checkpoint_every=0",
    "algo_kwargs={n_steps: 256, batch_size: 128, n_epochs: 2}",
    "progress_bar=false",
    "eval_seeds=[10000]",
    "env_kwargs={episode_steps: 100}",
    "eval_env_kwargs={episode_steps: 100}",
    "normalize_obs=true",
    "name=normalised",
]


@pytest.mark.slow
def test_an_agent_trained_with_vecnormalize_is_evaluated_with_it(tmp_path):
    """The loaded policy normalises as training did (frozen statistics), so it scores what
    the training code scores for the saved model and statistics."""
    import gymnasium as gym
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from agents.train import TrainConfig, evaluate, train

    cfg = TrainConfig.from_yaml(
        ROOT / "configs/agents/ppo_randomized.yaml", [*SHORT_PPO, f"out_dir={tmp_path}"]
    )
    run = train(cfg)
    assert (run / "vecnormalize.pkl").is_file()
    policy = SB3Policy(run)
    model = PPO.load(run / "model.zip", device="cpu")
    env = DummyVecEnv([lambda: gym.make(cfg.eval_env_id, **cfg.eval_env_kwargs)])
    saved = VecNormalize.load(str(run / "vecnormalize.pkl"), env)
    assert not np.allclose(saved.obs_rms.mean, 0.0)  # statistics were learnt
    obs = np.random.default_rng(0).uniform(-0.2, 1.2, (64, model.observation_space.shape[0]))
    obs = obs.astype(np.float32)
    got, _ = policy.predict(obs, deterministic=True)
    want, _ = model.predict(saved.normalize_obs(obs), deterministic=True)
    raw, _ = model.predict(obs, deterministic=True)
    np.testing.assert_array_equal(got, want)
    assert np.max(np.abs(got - raw)) > 1e-3  # without the statistics it would act otherwise
    stats = policy.model.vecnormalize.obs_rms
    mean, var, count = stats.mean.copy(), stats.var.copy(), stats.count
    saved.training = False
    assert evaluate(policy, cfg) == evaluate(model, cfg, saved)  # the training code's score
    np.testing.assert_array_equal(stats.mean, mean)  # evaluation never updates statistics
    np.testing.assert_array_equal(stats.var, var)
    assert stats.count == count and policy.model.vecnormalize.training is False
