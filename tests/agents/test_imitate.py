"""Behaviour cloning / DAgger from the oracle (agents/imitate.py)."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from agents.imitate import ImitationConfig, fit, imitate, make_student, regress, student_actions


def _config(tmp_path, name: str, **fields) -> ImitationConfig:
    base = {
        "name": name,
        "env_kwargs": {"episode_steps": 60, "max_episode_steps": 60, "history": 2},
        "n_envs": 4,
        "seed": 40_000,
        "oracle": {"horizon": 4},
        "iterations": 2,
        "steps_per_iteration": 80,
        "epochs": 20,
        "batch_size": 64,
        "policy_kwargs": {"net_arch": [32, 32]},
        "out_dir": str(tmp_path),
        "progress": False,
    }
    return ImitationConfig(**{**base, **fields})


def _rollout(folder, steps=40):
    import gymnasium as gym

    from agents.policy import load_agent

    policy = load_agent(str(folder))
    env = gym.make("PneumoActuatorRandomized-v1", episode_steps=60, max_episode_steps=60,
                   **policy.env_kwargs)  # fmt: skip
    obs, _ = env.reset(seed=3)
    acts = []
    for _ in range(steps):
        a, _ = policy.predict(obs, None, None, True)
        obs, *_ = env.step(a)
        acts.append(np.asarray(a).copy())
    return np.array(acts)


@pytest.mark.slow
def test_dagger_saves_loads_reproduces_and_learns_the_oracle(tmp_path):
    """A short DAgger run saves an agent the standard loader reads; loading twice and a second
    run with the same seed give the same actions; the regression explains most of the oracle
    actions' variance on its own data (loss < 0.5 × variance; an untrained actor's mean is
    ~0, so its loss is the mean square of the labels); the second iteration lets the student
    drive (beta = 0.5) and still records the oracle's labels."""
    run = imitate(_config(tmp_path, "a"))
    twin = imitate(_config(tmp_path, "b"))
    a, b, c = _rollout(run), _rollout(run), _rollout(twin)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(a, c)
    rows = (run / "imitation.csv").read_text().splitlines()
    head = rows[0].split(",")
    last = dict(zip(head, rows[-1].split(","), strict=True))
    first = dict(zip(head, rows[1].split(","), strict=True))
    assert int(first["student_steps"]) == 0  # iteration 0 is the oracle alone
    assert 0 < int(last["student_steps"]) < 4 * 80  # beta = 0.5: a share of the steps
    assert int(last["samples"]) == 2 * 4 * 80
    stats = yaml.safe_load((run / "dataset_stats.json").read_text())
    labels_ms = stats["oracle_action_square_mean"]
    assert labels_ms > 0
    assert float(last["loss"]) < 0.5 * stats["oracle_action_variance"]
    cfg = yaml.safe_load((run / "config.yaml").read_text())
    assert cfg["algo"] == "ppo" and cfg["imitation"]["iterations"] == 2
    assert cfg["_provenance"]["plant_version"] == "v1"


@pytest.mark.slow
def test_dagger_output_fine_tunes_with_ppo(tmp_path):
    """The imitation model is an ordinary PPO zip: agents.train continues it (init_from). The
    critic warm-up fits the student's discounted returns better than the best constant: its
    loss is below 0.9 × the returns' variance (an unfitted critic, which predicts ~0, has the
    variance plus the squared mean return; this tiny run measured 0.75 ×)."""
    from agents.train import TrainConfig, train

    run = imitate(_config(tmp_path, "bc", iterations=1, value_warmup_steps=800))
    stats = yaml.safe_load((run / "dataset_stats.json").read_text())
    assert stats["critic_warmup_loss"] < 0.9 * stats["critic_warmup_return_variance"]
    kw = {"episode_steps": 60, "max_episode_steps": 60, "history": 2}
    tuned = train(TrainConfig(
        name="ft", env_kwargs=kw, eval_env_kwargs=kw, n_envs=2, total_timesteps=128,
        eval_every=128, eval_seeds=[20_000], checkpoint_every=0,
        algo_kwargs={"n_steps": 64, "batch_size": 64, "n_epochs": 1},
        policy_kwargs={"net_arch": [32, 32]}, init_from=str(run / "model.zip"),
        out_dir=str(tmp_path), progress_bar=False,
    ))  # fmt: skip
    assert (tuned / "model.zip").is_file()
    assert _rollout(tuned).shape == (40, 1)


def test_l1_fits_the_median_where_mse_fits_the_mean(tmp_path):
    """On an ambiguous state the oracle fires a 0.8-duty pulse 30 % of the time and holds 0
    otherwise (its labels are mostly exact zeros and pulses): the MSE student learns the mean,
    0.24 (below the valves' 0.195-0.305 opening duties, so it moves nothing), the L1 student
    the median, 0. Tolerance 0.02 duty after 200 epochs of Adam from 0.5."""
    import torch

    rng = np.random.default_rng(0)
    x = torch.ones((1000, 1))
    y = torch.as_tensor(np.where(rng.random(1000) < 0.3, 0.8, 0.0), dtype=torch.float32)[:, None]
    cfg = _config(tmp_path, "x", epochs=200, batch_size=1000, learning_rate=0.02)
    fitted = {}
    for loss in ("mse", "l1"):
        w = torch.nn.Parameter(torch.full((1,), 0.5))
        regress([w], lambda xb, w=w: xb * w, x, y, cfg, np.random.default_rng(1), loss)
        fitted[loss] = float(w.detach())
    assert fitted["mse"] == pytest.approx(float(y.mean()), abs=0.02)
    assert fitted["l1"] == pytest.approx(0.0, abs=0.02)


@pytest.mark.slow
def test_zero_weight_fits_the_weighted_median(tmp_path):
    """The oracle fires a 0.8-duty pulse 60 % of the time on one ambiguous observation: the
    plain L1 student (zero_weight 1) fires it (the median, 0.8), the student with the zeros
    weighted 2 holds 0 (it fires only where the pulse's probability exceeds 2/3). Through
    :func:`fit` on a real student, so the config's weight reaches the loss. Tolerance 0.05
    duty after 300 epochs of Adam."""
    rng = np.random.default_rng(0)
    ys = np.where(rng.random(2000) < 0.6, 0.8, 0.0).astype(np.float32)
    fitted = {}
    for w in (1.0, 2.0):
        cfg = _config(tmp_path, "x", loss="l1", zero_weight=w, epochs=300, batch_size=2000,
                      learning_rate=0.01)  # fmt: skip
        policy = make_student(cfg).policy
        obs = np.tile(policy.observation_space.sample() * 0.0, (2000, 1)).astype(np.float32)
        fit(policy, obs, ys, cfg, np.random.default_rng(1))
        fitted[w] = float(student_actions(policy, obs[:1])[0, 0])
    assert fitted[1.0] == pytest.approx(0.8, abs=0.05)
    assert fitted[2.0] == pytest.approx(0.0, abs=0.05)


def test_config_rejects_bad_fields(tmp_path):
    with pytest.raises(ValueError, match=r"loss='huber' must be one of \['l1', 'mse'\]"):
        _config(tmp_path, "x", loss="huber")
    with pytest.raises(ValueError, match=r"beta_decay=1\.5"):
        _config(tmp_path, "x", beta_decay=1.5)
    with pytest.raises(ValueError, match="iterations"):
        _config(tmp_path, "x", iterations=0)
    with pytest.raises(ValueError, match=r"zero_weight=0"):
        _config(tmp_path, "x", zero_weight=0.0)
    bad = tmp_path / "c.yaml"
    bad.write_text("name: x\nbogus: 1\n")
    with pytest.raises(ValueError, match="bogus"):
        ImitationConfig.from_yaml(bad)


def test_student_with_features_is_built_and_config_checks_them(tmp_path):
    """``features`` puts agents.features.ErrorFeatures in front of the student's MLP (history
    2: 3 errors and 2 differences appended); a bad gain is an error naming the field."""
    from agents.features import ErrorFeatures
    from agents.imitate import make_student

    cfg = _config(tmp_path, "f", features={"error_gain": 100.0})
    student = make_student(cfg)
    ext = student.policy.features_extractor
    assert isinstance(ext, ErrorFeatures)
    assert ext.features_dim == student.observation_space.shape[0] + 5
    with pytest.raises(ValueError, match=r"FeatureConfig\.error_gain"):
        _config(tmp_path, "x", features={"error_gain": -1.0})


@pytest.mark.slow
def test_dagger_with_features_saves_loads_and_exports_its_actions(tmp_path):
    """A short DAgger run with magnified-error inputs saves an agent the standard loader reads
    (the extractor comes back from model.zip), loading twice gives the same actions, and the
    exported torch-free actor (what the evaluation harness runs) reproduces SB3's actions on
    the rollout's observations to 1e-5."""
    import gymnasium as gym

    from agents.export import actor_from_sb3
    from agents.features import ErrorFeatures
    from agents.policy import load_agent

    run = imitate(_config(tmp_path, "feat", iterations=1, features={"error_gain": 100.0}))
    a, b = _rollout(run), _rollout(run)
    np.testing.assert_array_equal(a, b)
    policy = load_agent(str(run))
    assert isinstance(policy.model.policy.features_extractor, ErrorFeatures)
    env = gym.make("PneumoActuatorRandomized-v1", episode_steps=60, max_episode_steps=60,
                   **policy.env_kwargs)  # fmt: skip
    obs, _ = env.reset(seed=5)
    seen = []
    for _ in range(40):
        seen.append(obs)
        act, _ = policy.model.predict(obs, deterministic=True)
        obs, *_ = env.step(act)
    seen = np.array(seen)
    want = policy.model.predict(seen, deterministic=True)[0]
    np.testing.assert_allclose(actor_from_sb3(policy.model).predict(seen)[0], want, atol=1e-5)


def test_parameter_labels_are_the_episode_summary_and_follow_resets():
    """:func:`parameter_labels` reads the same values as ``info["episode_params"]`` (the
    randomisation's episode summary) and, recorded by :func:`collect`, changes exactly at the
    steps after an episode ends (same-step autoreset: the new episode's first observation)."""
    import gymnasium as gym
    from gymnasium.vector import AutoresetMode

    import pneumo_env  # noqa: F401
    from agents.imitate import PARAMETER_LABELS, collect, parameter_labels
    from baselines import make_policy

    venv = gym.make_vec("PneumoActuatorRandomized-v1", num_envs=3, episode_steps=25,
                        max_episode_steps=25, autoreset_mode=AutoresetMode.SAME_STEP,
                        threads=1).unwrapped  # fmt: skip
    obs, info = venv.reset(seed=[5, 6, 7])
    got = parameter_labels(venv)
    for j, name in enumerate(PARAMETER_LABELS):
        np.testing.assert_allclose(got[:, j], np.asarray(info["episode_params"][name], float))
    assert np.ptp(got[:, 0]) > 0  # the coils differ between the sub-envs
    expert = make_policy("pid", {})
    _, _, obs, info, _, ps = collect(
        venv, expert, None, obs, info, 1.0, np.random.default_rng(0), 60, labels=True
    )
    ps = ps.reshape(60, 3, -1)
    np.testing.assert_array_equal(ps[0], got)
    changed = np.any(ps[1:] != ps[:-1], axis=2)  # (59, 3)
    np.testing.assert_array_equal(np.flatnonzero(changed[:, 0]) + 1, [25, 50])
    np.testing.assert_array_equal(ps[-1], parameter_labels(venv))


def test_parameter_head_fits_an_identifiable_label_and_leaves_out_constants(tmp_path):
    """Through :func:`fit`, the auxiliary head learns a label that is a function of the
    observation (R^2 > 0.9 after 60 epochs on 2000 samples) while the actor still fits the
    actions (loss below a third of the actions' mean square); a label that never varies is
    left out (R^2 NaN, MSE 0); fit without a head is deterministic given the seed."""
    import torch

    from agents.imitate import ParameterHead

    cfg = _config(tmp_path, "x", aux_parameter_weight=0.5, epochs=60, batch_size=200)
    policy = make_student(cfg).policy
    rng = np.random.default_rng(0)
    obs = np.stack([policy.observation_space.sample() for _ in range(2000)]).astype(np.float32)
    ys = np.tanh(obs[:, 0]).astype(np.float32) * 0.5
    labels = np.stack([obs[:, 1] * 3.0 + 7.0, np.full(2000, 2.0)], axis=1).astype(np.float64)
    head = ParameterHead(policy, 2)
    loss = fit(policy, obs, ys, cfg, rng, head, labels)
    r2 = head.r2(obs, labels)
    assert r2[0] > 0.9 and np.isnan(r2[1])
    assert head.mse(obs, labels)[1] == 0.0
    assert np.isfinite(loss)
    fitted = student_actions(policy, obs)[:, 0]
    assert float(np.mean((fitted - ys) ** 2)) < float(np.mean(ys**2)) / 10
    plain = [make_student(_config(tmp_path, "y")).policy for _ in range(2)]
    torch.manual_seed(0)
    a = fit(plain[0], obs, ys, _config(tmp_path, "y", epochs=2), np.random.default_rng(1))
    b = fit(plain[1], obs, ys, _config(tmp_path, "y", epochs=2), np.random.default_rng(1))
    assert a == b
    with pytest.raises(ValueError, match=r"aux_parameter_weight=-1"):
        _config(tmp_path, "x", aux_parameter_weight=-1.0)


@pytest.mark.slow
def test_dagger_with_parameter_head_saves_an_ordinary_agent(tmp_path):
    """A short DAgger run with the auxiliary head records its fit per iteration and each
    parameter's R^2 on unseen data, and saves an agent whose network has exactly the tensors
    of the same run without the head (the head is training-only) and that reproduces its
    actions on reload."""
    import torch

    run = imitate(_config(tmp_path, "aux", aux_parameter_weight=0.3))
    plain = imitate(_config(tmp_path, "plain"))
    stats = yaml.safe_load((run / "dataset_stats.json").read_text())
    r2 = stats["aux_parameter_r2_new_data"]
    from agents.imitate import PARAMETER_LABELS

    assert list(r2) == list(PARAMETER_LABELS)
    rows = (run / "imitation.csv").read_text().splitlines()
    head = rows[0].split(",")
    assert "aux_mse" in head and "aux_r2_new_data_mean" in head
    from stable_baselines3 import PPO

    keys = {name: PPO.load(f / "model.zip", device="cpu").policy.state_dict() for name, f in
            (("aux", run), ("plain", plain))}  # fmt: skip
    assert {k: v.shape for k, v in keys["aux"].items()} == {
        k: v.shape for k, v in keys["plain"].items()
    }
    assert not all(torch.equal(keys["aux"][k], keys["plain"][k]) for k in keys["aux"])
    np.testing.assert_array_equal(_rollout(run), _rollout(run))


RESIDUAL_ENV = {"episode_steps": 60, "max_episode_steps": 60, "history": 2,
                "include_coil_resistance": True}  # fmt: skip


def test_residual_labels_make_the_oracle_drive_as_without_them():
    """With the oracle driving (beta = 1), collecting in the residual form (scale 2) visits
    the same states as the plain form over 100 steps with an episode end (same raw
    observations, 1e-5) and records labels that the residual composition turns back into
    the oracle's duties (1e-5); the student's inputs are the raw observation plus the base
    duty, which is the resistance feedforward's on that observation."""
    import gymnasium as gym
    from gymnasium.vector import AutoresetMode

    from agents.imitate import collect, make_oracle
    from agents.residual import BatchedResidual, ResidualConfig

    cfg = _config(Path("."), "x", env_kwargs=RESIDUAL_ENV)
    out = {}
    for form in ("plain", "residual"):
        venv = gym.make_vec(cfg.env_id, num_envs=3, autoreset_mode=AutoresetMode.SAME_STEP,
                            **RESIDUAL_ENV).unwrapped  # fmt: skip
        obs, info = venv.reset(seed=[5, 6, 7])
        oracle = make_oracle(cfg).bind(venv)
        oracle.reset()
        oracle.observe(venv, info)
        res = None
        if form == "residual":
            res = BatchedResidual(ResidualConfig(base="resistance_feedforward", scale=2.0), venv)
        xs, ys, *_ = collect(venv, oracle, None, obs, info, 1.0, np.random.default_rng(0), 100,
                             residual=res)  # fmt: skip
        out[form] = (xs, ys)
        venv.close()
    (xp, yp), (xr, yr) = out["plain"], out["residual"]
    assert xr.shape == (300, xp.shape[1] + 1)
    np.testing.assert_allclose(xr[:, : xp.shape[1]], xp, atol=1e-5)
    duty = np.clip(xr[:, -1] + 2.0 * yr, -1.0, 1.0)
    np.testing.assert_allclose(duty, yp, atol=1e-5)
    assert np.abs(yp).max() > 0.1 and np.abs(xr[:, -1]).max() > 0.1  # both move the valves
    rff = _rff_on(RESIDUAL_ENV)
    np.testing.assert_allclose(rff.predict(xp[:1], None, np.array([True]))[0][0, 0],
                               xr[0, -1], atol=1e-6)  # fmt: skip


def _rff_on(env_kwargs):
    import gymnasium as gym

    from baselines import make_policy

    return make_policy("resistance_feedforward", None).bind(
        gym.make("PneumoActuatorRandomized-v1", **env_kwargs)
    )


@pytest.mark.slow
def test_residual_student_saves_loads_as_a_residual_agent_and_fine_tunes(tmp_path):
    """A short residual DAgger run (resistance feedforward, scale 2, with the critic warm-up)
    saves an agent the standard loader reads as a residual agent with the base's frozen
    config, reproduces its actions on reload and from a second run with the same seed, and
    agents.train continues it with the same residual (init_from)."""
    from agents.policy import load_agent
    from agents.train import TrainConfig, train

    residual = {"base": "resistance_feedforward", "scale": 2.0}
    fields = {"env_kwargs": RESIDUAL_ENV, "residual": residual, "value_warmup_steps": 200,
              "features": {"error_gain": 100.0}}  # fmt: skip
    run = imitate(_config(tmp_path, "res", **fields))
    twin = imitate(_config(tmp_path, "res_twin", **fields))
    cfg = yaml.safe_load((run / "config.yaml").read_text())
    assert cfg["residual"]["base"] == "resistance_feedforward"
    assert "feedforward_scale" in cfg["residual"]["base_config"]
    assert load_agent(str(run))._residual is not None
    np.testing.assert_array_equal(_rollout(run), _rollout(run))
    np.testing.assert_array_equal(_rollout(run), _rollout(twin))
    tuned = train(TrainConfig(
        name="ft", env_kwargs=RESIDUAL_ENV, eval_env_kwargs=RESIDUAL_ENV, n_envs=2,
        total_timesteps=128, eval_every=128, eval_seeds=[20_000], checkpoint_every=0,
        algo_kwargs={"n_steps": 64, "batch_size": 64, "n_epochs": 1}, residual=residual,
        policy_kwargs={"net_arch": [32, 32]}, init_from=str(run / "model.zip"),
        out_dir=str(tmp_path), progress_bar=False,
    ))  # fmt: skip
    assert _rollout(tuned).shape == (40, 1)


def test_residual_config_is_checked_before_any_data(tmp_path):
    """A bad residual field names itself; a base that needs the coil resistance on an env
    without it fails in check_env, before collection."""
    from agents.imitate import check_env

    with pytest.raises(ValueError, match="scale"):
        _config(tmp_path, "x", residual={"base": "pid", "scale": 0.0})
    with pytest.raises(ValueError, match="base"):
        _config(tmp_path, "x", residual={"base": "oracle"})
    with pytest.raises(ValueError, match="residual"):
        _config(tmp_path, "x", residual=["pid"])
    cfg = _config(tmp_path, "x", residual={"base": "resistance_feedforward", "scale": 2.0})
    with pytest.raises(ValueError, match="include_coil_resistance"):
        check_env(cfg)
