"""Short training runs of each algorithm: they complete, save, load and reproduce."""

import numpy as np
import pytest

from agents.train import TrainConfig, train

CONFIGS = {
    "ppo": "configs/agents/ppo_randomized.yaml",
    "sac": "configs/agents/sac_randomized.yaml",
}
SHORT = {
    "ppo": [
        "total_timesteps=1024",
        "n_envs=2",
        "eval_every=1024",
        "checkpoint_every=0",
        "algo_kwargs={n_steps: 256, batch_size: 128, n_epochs: 2}",
    ],
    "sac": [
        "total_timesteps=600",
        "eval_every=600",
        "checkpoint_every=0",
        "algo_kwargs={learning_starts: 200, batch_size: 64, buffer_size: 2000}",
    ],
}


def _short(algo, tmp_path, name, seed=0):
    over = SHORT[algo] + [
        f"out_dir={tmp_path}",
        f"name={name}",
        f"seed={seed}",
        "progress_bar=false",
        "eval_seeds=[10000]",
        "env_kwargs={episode_steps: 100}",
        "eval_env_kwargs={episode_steps: 100}",
    ]
    return TrainConfig.from_yaml(CONFIGS[algo], over)


@pytest.mark.slow
@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_short_training_saves_loads_and_reproduces(algo, tmp_path, monkeypatch):
    from pathlib import Path

    from stable_baselines3 import PPO, SAC

    cls = {"ppo": PPO, "sac": SAC}[algo]
    trained = {}  # the in-memory model at the moment train() saves the final model.zip
    save = cls.save

    def spy(self, path, *args, **kwargs):
        name = Path(path).name  # train() saves atomically: via ".model.zip.<id>.tmp.zip"
        if name in ("model", "model.zip") or name.startswith(".model.zip."):
            trained["model"] = self
        return save(self, path, *args, **kwargs)

    monkeypatch.setattr(cls, "save", spy)
    run = train(_short(algo, tmp_path, "a"))
    for f in (
        "model.zip",
        "best_model.zip",
        "config.yaml",
        "learning_curve.csv",
        "learning_curve.png",
        "final_eval.json",
    ):
        assert (run / f).exists(), f
    model = cls.load(run / "model.zip", device="cpu")
    obs = np.random.default_rng(0).uniform(-0.2, 1.0, (16, model.observation_space.shape[0]))
    obs = obs.astype(np.float32)
    a1, _ = model.predict(obs, deterministic=True)
    a0, _ = trained["model"].predict(obs, deterministic=True)
    np.testing.assert_array_equal(a1, a0)  # loaded == the model that was saved
    again = cls.load(run / "model.zip", device="cpu")
    a2, _ = again.predict(obs, deterministic=True)
    np.testing.assert_array_equal(a1, a2)
    # Same seed, same result: a second run gives the same policy outputs.
    run_b = train(_short(algo, tmp_path, "b"))
    b, _ = cls.load(run_b / "model.zip", device="cpu").predict(obs, deterministic=True)
    np.testing.assert_array_equal(a1, b)
    assert len((run / "learning_curve.csv").read_text().splitlines()) >= 2


def test_config_rejects_unknown_field_and_bad_algo(tmp_path):
    with pytest.raises(ValueError, match="no field 'lr'"):
        TrainConfig.from_yaml(CONFIGS["ppo"], ["lr=0.1"])
    with pytest.raises(ValueError, match="algo='dqn'"):
        TrainConfig.from_yaml(CONFIGS["ppo"], ["algo=dqn"])
    with pytest.raises(ValueError, match="total_timesteps"):
        TrainConfig.from_yaml(CONFIGS["ppo"], ["total_timesteps=0"])
