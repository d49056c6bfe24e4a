"""Short training runs of each algorithm: they complete, save, load and reproduce."""

import re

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


def test_env_groups_are_checked_and_named_in_errors(tmp_path):
    from agents.train import check_envs

    with pytest.raises(ValueError, match=r"sum to 3, not n_envs=2"):
        _method(tmp_path, "g", env_groups=[{"n_envs": 1}, {"n_envs": 2}])
    with pytest.raises(ValueError, match=r"env_groups\[1\] has no field\(s\) \['envs'\]"):
        _method(tmp_path, "g", env_groups=[{"n_envs": 1}, {"envs": 1}])
    with pytest.raises(ValueError, match=r"env_groups\[0\]\.n_envs"):
        _method(tmp_path, "g", env_groups=[{"n_envs": 0}, {"n_envs": 2}])
    with pytest.raises(ValueError, match=r"must be a non-empty list"):
        _method(tmp_path, "g", env_groups=[])
    cfg = _method(
        tmp_path,
        "g",
        env_groups=[{"n_envs": 1, "env_kwargs": {"opening_weight": -1}}, {"n_envs": 1}],
    )
    assert cfg.group_sizes() == [1, 1]
    assert cfg.sub_env_kwargs()[0]["opening_weight"] == -1
    assert cfg.sub_env_kwargs()[0]["episode_steps"] == 100  # the shared options stay
    with pytest.raises(ValueError, match=r"env_groups\[0\]\.env_kwargs.*opening_weight"):
        check_envs(cfg)


def _method(tmp_path, name: str, **fields) -> TrainConfig:
    base = {
        "name": name,
        "env_id": "PneumoActuatorRandomized-v1",
        "env_kwargs": {"episode_steps": 100, "max_episode_steps": 100},
        "eval_env_kwargs": {"episode_steps": 100, "max_episode_steps": 100},
        "n_envs": 2,
        "total_timesteps": 256,
        "eval_every": 256,
        "eval_seeds": [10_000],
        "checkpoint_every": 0,
        "algo_kwargs": {"n_steps": 64, "batch_size": 64, "n_epochs": 1},
        "out_dir": str(tmp_path),
        "progress_bar": False,
    }
    for key, value in fields.items():
        if isinstance(value, dict) and isinstance(base.get(key), dict):
            base[key] = {**base[key], **value}
        else:
            base[key] = value
    return TrainConfig.from_dict(base)


_GROUPS = [  # a dearer opening on sine and chirp references (issue "Agents that generalise")
    {
        "n_envs": 1,
        "env_kwargs": {
            "opening_weight": 1.0,
            "reference": {"type": "family_mixture", "names": ["sine", "chirp"]},
        },
    },
    {"n_envs": 1},
]
METHODS = {
    "native_vec_env": {"vec_env": "native"},
    "env_groups_native": {"vec_env": "native", "env_groups": _GROUPS},
    "env_groups_dummy": {"vec_env": "dummy", "env_groups": _GROUPS},
    "reference_history": {
        "vec_env": "native",
        "env_kwargs": {"history": 2, "reference_history": 3},
        "eval_env_kwargs": {"history": 2, "reference_history": 3},
    },
    "identification_filter": {
        "vec_env": "native",
        "env_kwargs": {"history": 2, "identification_window": 20},
        "eval_env_kwargs": {"history": 2, "identification_window": 20},
    },
    "recurrent_ppo": {"algo": "recurrent_ppo"},
    "asymmetric_critic": {
        "asymmetric_critic": True,
        "env_kwargs": {"privileged": True},
        "eval_env_kwargs": {"privileged": True},
    },
    "asymmetric_residual": {
        "asymmetric_critic": True,
        "residual": {"base": "pid", "scale": 0.2},
        "env_kwargs": {"privileged": True, "history": 1},
        "eval_env_kwargs": {"privileged": True, "history": 1},
    },
    "residual_pct_reward": {
        "residual": {"base": "fuzzy_i", "scale": 0.2},
        "env_kwargs": {"error_weight": 100.0, "opening_weight": 2.0, "history": 2},
        "eval_env_kwargs": {"error_weight": 100.0, "opening_weight": 2.0, "history": 2},
    },
}


@pytest.mark.slow
@pytest.mark.parametrize("method", sorted(METHODS))
def test_short_run_of_each_method_saves_loads_and_reproduces(method, tmp_path):
    """Each training method of issue 'Agents that generalise': a short run saves; the loaded
    agent (through the same loader the evaluation uses) reproduces the run's own actions and a
    second run with the same seed gives the same policy."""
    import gymnasium as gym

    from agents.policy import load_agent

    run = train(_method(tmp_path, f"{method}_a", **METHODS[method]))
    twin = train(_method(tmp_path, f"{method}_b", **METHODS[method]))
    kwargs = {"episode_steps": 50, "max_episode_steps": 50, **METHODS[method].get("env_kwargs", {})}
    actions = []
    for folder in (run, run, twin):
        policy = load_agent(str(folder))
        for key in ("history", "reference_history", "identification_window"):  # what it observes
            if key in kwargs:
                assert policy.env_kwargs[key] == kwargs[key]
        env = gym.make("PneumoActuatorRandomized-v1", **kwargs)
        policy.bind(env)
        policy.reset()
        obs, _ = env.reset(seed=3)
        state, start, acts = None, np.ones(1, bool), []
        for _ in range(30):
            a, state = policy.predict(obs, state, start, True)
            start = np.zeros(1, bool)
            obs, *_ = env.step(a)
            acts.append(np.asarray(a).copy())
        actions.append(np.array(acts))
    np.testing.assert_array_equal(actions[0], actions[1])  # loading twice: the same agent
    np.testing.assert_array_equal(actions[0], actions[2])  # same seed: the same training
    prov = __import__("yaml").safe_load((run / "config.yaml").read_text())["_provenance"]
    assert prov["plant_version"] == "v1" and prov["git_revision"] and prov["package_version"]


@pytest.mark.slow
def test_asymmetric_actor_ignores_the_privileged_entries(tmp_path):
    from stable_baselines3 import PPO

    from agents.export import actor_from_sb3

    run = train(_method(tmp_path, "asym", **METHODS["asymmetric_critic"]))
    model = PPO.load(run / "model.zip", device="cpu")
    rng = np.random.default_rng(0)
    space = model.observation_space
    obs = rng.uniform(space.low, space.high, (200, space.shape[0])).astype(np.float32)
    other = obs.copy()
    other[:, -7:] = rng.uniform(space.low[-7:], space.high[-7:], (200, 7))  # privileged
    a, _ = model.predict(obs, deterministic=True)
    b, _ = model.predict(other, deterministic=True)
    np.testing.assert_array_equal(a, b)
    actor = actor_from_sb3(model)
    np.testing.assert_allclose(actor.predict(obs)[0], a, atol=1e-5)
    np.testing.assert_array_equal(actor.predict(obs)[0], actor.predict(other)[0])


@pytest.mark.slow
def test_init_from_continues_a_saved_model(tmp_path):
    from stable_baselines3 import PPO

    first = train(_method(tmp_path, "first"))
    again = train(_method(tmp_path, "again", init_from=str(first / "model.zip")))
    obs = np.random.default_rng(1).uniform(-0.2, 1.0, (32, 4)).astype(np.float32)
    a = PPO.load(first / "model.zip", device="cpu").predict(obs, deterministic=True)[0]
    b = PPO.load(again / "model.zip", device="cpu").predict(obs, deterministic=True)[0]
    assert not np.array_equal(a, b)  # it kept training from the first model's weights
    assert np.max(np.abs(a - b)) < 0.5  # ... a small step away from it, not a fresh network
    with pytest.raises(ValueError, match="init_from"):
        _method(tmp_path, "bad", init_from=str(tmp_path / "missing.zip"))


def test_init_widen_continues_a_saved_model_on_a_wider_observation(tmp_path):
    """A model trained without the past references continues with 3 of them: the run's
    first evaluation (before any update) equals the saved model's on the same episodes to
    1 % (not bit for bit: the wider float32 sums differ by ~1e-7 in the action, and an on/off
    valve turns that into a slightly different pulse now and then; open loop the two agree to
    1e-6, tests/agents/test_widen.py), the saved result observes 3 more entries, and it kept
    training (its actions moved)."""
    from stable_baselines3 import PPO

    first = train(_method(tmp_path, "first"))
    wide = {"reference_history": 3}
    cfg = _method(
        tmp_path, "wide", init_from=str(first / "model.zip"), init_widen=True,
        env_kwargs=wide, eval_env_kwargs=wide,
    )  # fmt: skip
    run = train(cfg)
    curve_first = (first / "learning_curve.csv").read_text().splitlines()
    curve_wide = (run / "learning_curve.csv").read_text().splitlines()
    last_of_first = curve_first[-1].split(",")
    first_of_wide = curve_wide[1].split(",")
    for col in (2, 4, 5):  # return_mean, error_weighted_mean, openings_mean
        assert float(first_of_wide[col]) == pytest.approx(float(last_of_first[col]), rel=1e-2)
    old = PPO.load(first / "model.zip", device="cpu")
    new = PPO.load(run / "model.zip", device="cpu")
    assert new.observation_space.shape[0] == old.observation_space.shape[0] + 3
    obs = np.random.default_rng(1).uniform(0.0, 1.0, (32, 7)).astype(np.float32)
    a = old.predict(obs[:, :4], deterministic=True)[0]
    b = new.predict(obs, deterministic=True)[0]
    assert not np.array_equal(a, b) and np.max(np.abs(a - b)) < 0.5
    with pytest.raises(ValueError, match="init_widen needs init_from"):
        _method(tmp_path, "bad", init_widen=True)


def test_init_log_std_resets_the_exploration_noise_of_a_loaded_model(tmp_path):
    """With a zero step size nothing trains: the continued model has the first one's mean
    actions and exactly the log-std it was given."""
    from stable_baselines3 import PPO

    first = train(_method(tmp_path, "first", policy_kwargs={"log_std_init": -1.0}))
    again = train(_method(tmp_path, "again", init_from=str(first / "model.zip"),
                          init_log_std=-3.0, algo_kwargs={"learning_rate": 0.0}))  # fmt: skip
    a = PPO.load(first / "model.zip", device="cpu")
    b = PPO.load(again / "model.zip", device="cpu")
    assert abs(float(a.policy.log_std.detach()[0]) + 1.0) < 0.01  # trained a little
    np.testing.assert_array_equal(b.policy.log_std.detach().numpy(), [-3.0])
    obs = np.random.default_rng(1).uniform(-0.2, 1.0, (32, 4)).astype(np.float32)
    np.testing.assert_array_equal(a.predict(obs, deterministic=True)[0],
                                  b.predict(obs, deterministic=True)[0])  # fmt: skip
    for fields, message in (
        ({"init_log_std": -3.0}, "init_log_std needs init_from"),
        ({"init_from": str(first / "model.zip"), "init_log_std": float("nan")}, "init_log_std=nan"),
        ({"init_from": str(first / "model.zip"), "init_log_std": 5.0}, "[-10, 2]"),
    ):
        with pytest.raises(ValueError, match=re.escape(message)):
            _method(tmp_path, "bad", **fields)


@pytest.mark.slow
def test_recurrent_agent_runs_in_the_suite_with_its_lstm_state(tmp_path):
    """The suite runs a RecurrentPPO agent through SB3's batched predict (no exported actor):
    a batch of 3 seeds gives each seed's row of a batch of one, so every row carries its own
    LSTM state."""
    from pneumo_env.evaluation.suite import run_jobs, suite_jobs

    run = train(_method(tmp_path, "lstm", **METHODS["recurrent_ppo"]))
    spec = f"agent:{run}"
    together = run_jobs(suite_jobs([spec], ["step_ladder"], ["default"], [9000, 9001, 9002],
                                   steps=80))  # fmt: skip
    alone = [run_jobs(suite_jobs([spec], ["step_ladder"], ["default"], [s], steps=80))[0]
             for s in (9000, 9001, 9002)]  # fmt: skip
    for a, b in zip(together, alone, strict=True):
        assert a["seed"] == b["seed"]
        assert a["mean_abs_error_pct"] == pytest.approx(b["mean_abs_error_pct"], rel=1e-5)
        assert a["openings_total"] == b["openings_total"]


def test_linear_learning_rate_schedule_is_checked_and_reaches_sb3(tmp_path):
    """``learning_rate: {linear: [1e-3, 1e-4]}``: the schedule is 1e-3 at the first update
    and 1e-4 at the end (to 1e-12); bad forms name the field; a short PPO run trains with it:
    the saved model's schedule is the same, and the optimiser's last step size is the end
    value (256 steps in 2 updates of 128: SB3 sets the step size after collecting a rollout,
    so the last update runs at progress 0)."""
    from stable_baselines3 import PPO

    from agents.train import LinearSchedule
    from pneumo_env.errors import UserError

    sched = LinearSchedule.from_config({"linear": [1e-3, 1e-4]})
    assert abs(sched(1.0) - 1e-3) < 1e-12 and abs(sched(0.0) - 1e-4) < 1e-12
    assert abs(sched(0.5) - 5.5e-4) < 1e-12
    for bad, match in (
        ({"linear": [1e-3]}, r"learning_rate=.*must be a number or"),
        ({"cosine": [1e-3, 0.0]}, r"learning_rate=.*must be a number or"),
        ({"linear": [1e-4, 1e-3]}, r"0 <= end <= start"),
        ({"linear": [0.0, 0.0]}, r"0 < start"),
        ({"linear": [float("nan"), 0.0]}, r"start=nan must be a finite number"),
    ):
        with pytest.raises(UserError, match=match):
            _method(tmp_path, "bad", algo_kwargs={"learning_rate": bad})
    cfg = _method(
        tmp_path, "lin", vec_env="native",
        algo_kwargs={"n_steps": 64, "learning_rate": {"linear": [1e-3, 1e-4]}},
    )  # fmt: skip
    model = PPO.load(train(cfg) / "model.zip", device="cpu")
    assert abs(model.lr_schedule(1.0) - 1e-3) < 1e-12
    assert abs(model.lr_schedule(0.0) - 1e-4) < 1e-12
    last = model.policy.optimizer.param_groups[0]["lr"]
    assert abs(last - 1e-4) < 1e-12


def test_init_widen_with_an_anchor_onto_the_identification_filter(tmp_path):
    """A saved model continued on the observation with the identification filter (5 more
    entries), anchored to itself: the config is accepted, the run saves a model that observes
    the 5 entries, and before any update the widened learner acts as its anchor (the
    first evaluation equals the saved model's to 1 %, as in the test above)."""
    from stable_baselines3 import PPO

    first = train(_method(tmp_path, "first"))
    wide = {"identification_window": 50}
    run = train(
        _method(
            tmp_path, "wide", init_from=str(first / "model.zip"), init_widen=True,
            anchor_weight=8.0, env_kwargs=wide, eval_env_kwargs=wide,
        )
    )  # fmt: skip
    old = PPO.load(first / "model.zip", device="cpu")
    new = PPO.load(run / "model.zip", device="cpu")
    assert new.observation_space.shape[0] == old.observation_space.shape[0] + 5
    last_of_first = (first / "learning_curve.csv").read_text().splitlines()[-1].split(",")
    first_of_wide = (run / "learning_curve.csv").read_text().splitlines()[1].split(",")
    for col in (4, 5):  # error_weighted_mean, openings_mean
        assert float(first_of_wide[col]) == pytest.approx(float(last_of_first[col]), rel=1e-2)
