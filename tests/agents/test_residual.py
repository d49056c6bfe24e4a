"""Residual RL: the wrapper, the composed policy and a short residual training run."""

import gymnasium as gym
import numpy as np
import pytest

import pneumo_env  # noqa: F401
from agents.residual import ResidualConfig, ResidualPolicy, ResidualWrapper, augment, combine
from agents.train import TrainConfig, train
from baselines import make_policy
from pneumo_env.envs.observation import ObservationLayout

KW = {"history": 4, "include_coil_resistance": True, "episode_steps": 150}


class ZeroModel:
    """A model whose correction is always 0 (checks the composition, not learning)."""

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        return np.zeros((*np.shape(obs)[:-1], 1), np.float32), state


def _run_plain(base, seed, n):
    env = gym.make("PneumoActuatorRandomized-v1", **KW)
    obs, _ = env.reset(seed=seed)
    policy = make_policy(base, None)
    start, positions = True, []
    for _ in range(n):
        u, _ = policy.predict(obs, None, np.array([start]))
        start = False
        obs, _, _, _, info = env.step(u)
        positions.append(info["state"]["piston_position_m"])
    return np.array(positions)


@pytest.mark.parametrize("base", ["p_feedforward", "fuzzy_i"])
def test_zero_correction_is_the_base_controller_step_for_step(base):
    n = 150
    env = ResidualWrapper(gym.make("PneumoActuatorRandomized-v1", **KW), {"base": base})
    obs, _ = env.reset(seed=7)
    assert obs.shape == (env.env.observation_space.shape[0] + 1,)
    positions = []
    for _ in range(n):
        obs, _, _, _, info = env.step(np.zeros(1, np.float32))
        assert info["residual_action"] == 0.0
        positions.append(info["state"]["piston_position_m"])
    np.testing.assert_array_equal(np.array(positions), _run_plain(base, 7, n))


@pytest.mark.filterwarnings("ignore:.*different from the unwrapped")
def test_wrapper_passes_both_env_checkers_and_bounds_the_observation():
    from gymnasium.utils.env_checker import check_env
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    env = ResidualWrapper(gym.make("PneumoActuatorRandomized-v1", **KW))
    check_env(env, skip_render_check=True)
    sb3_check_env(env, warn=True)
    obs, _ = env.reset(seed=0)
    for _ in range(50):
        obs, *_ = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs)


def test_correction_is_added_scaled_and_the_sum_saturates():
    np.testing.assert_allclose(combine(np.array([0.2]), np.array([0.5]), 0.3), [0.35], atol=1e-7)
    assert combine(np.array([0.9]), np.array([1.0]), 0.3)[0] == 1.0
    assert combine(np.array([-0.9]), np.array([-5.0]), 0.3)[0] == -1.0
    # |a| > 1 is clipped before scaling: at most `scale` of correction
    np.testing.assert_allclose(combine(np.array([0.0]), np.array([3.0]), 0.3), [0.3], atol=1e-7)
    assert augment(np.zeros((2, 4)), np.ones((2, 1)), ObservationLayout()).shape == (2, 5)


def test_wrapper_records_both_parts_of_the_duty():
    env = ResidualWrapper(gym.make("PneumoActuatorRandomized-v1", **KW), {"scale": 0.5})
    obs, _ = env.reset(seed=1)
    u_base = obs[-1]
    _, _, _, _, info = env.step(np.array([0.4], np.float32))
    assert info["base_action"] == pytest.approx(u_base, abs=1e-6)
    expected = float(np.clip(u_base + 0.2, -1, 1)) - u_base
    assert info["residual_action"] == pytest.approx(expected, abs=1e-6)
    assert info["duties"]["supply"] + info["duties"]["exhaust"] == pytest.approx(
        abs(u_base + info["residual_action"]), abs=1e-6
    )


def test_bad_configs_name_the_field():
    with pytest.raises(ValueError, match="ResidualConfig.base='oracle'"):
        ResidualConfig(base="oracle")
    with pytest.raises(ValueError, match=r"ResidualConfig.scale=0.*\(0, 2\]"):
        ResidualConfig(scale=0)
    with pytest.raises(ValueError, match="no field"):
        ResidualConfig.from_dict({"bas": "pid"})
    with pytest.raises(ValueError, match="signed action"):
        ResidualWrapper(gym.make("PneumoActuator-v1", action_mode="two_channel"))
    with pytest.raises(ValueError, match="needs include_coil_resistance=True"):
        ResidualWrapper(gym.make("PneumoActuator-v1"), {"base": "resistance_feedforward"})
    with pytest.raises(ValueError, match="TrainConfig.residual"):
        TrainConfig(residual="fuzzy_i")


def test_residual_policy_with_zero_model_scores_as_the_base_in_the_harness():
    from pneumo_env.evaluation.runner import run_episode

    policy = ResidualPolicy(ZeroModel(), ResidualConfig(base="fuzzy_i"))
    kw = {"episode_steps": 200}
    a = run_episode(policy, "PneumoActuatorRandomized-v1", seed=3, env_kwargs=kw)
    b = run_episode(
        make_policy("fuzzy_i", None), "PneumoActuatorRandomized-v1", seed=3, env_kwargs=kw
    )
    np.testing.assert_array_equal(a.position, b.position)
    np.testing.assert_array_equal(a.action, b.action)


@pytest.mark.slow
def test_short_residual_training_saves_loads_and_evaluates_like_training(tmp_path):
    """The harness policy built from a residual run equals the model on the wrapped env."""
    from agents.policy import SB3Policy

    over = [
        "total_timesteps=512",
        "n_envs=2",
        "eval_every=512",
        "checkpoint_every=0",
        "algo_kwargs={n_steps: 256, batch_size: 128, n_epochs: 2}",
        f"out_dir={tmp_path}",
        "name=res",
        "progress_bar=false",
        "eval_seeds=[10000]",
        "env_kwargs={history: 4, include_coil_resistance: true, episode_steps: 100}",
        "eval_env_kwargs={history: 4, include_coil_resistance: true, episode_steps: 100}",
    ]
    cfg = TrainConfig.from_yaml("configs/agents/ppo_residual_pff.yaml", over)
    run = train(cfg)
    policy = SB3Policy(run)
    assert policy.name == "PPO (res) on p_feedforward"
    # what the policy observes travels with it; the training episode length does not
    assert policy.env_kwargs == {"history": 4, "include_coil_resistance": True}
    best = SB3Policy(run / "best_model.zip")  # the held-out best, same run folder
    assert best.name == "PPO (res, best_model) on p_feedforward"
    assert best.env_kwargs == policy.env_kwargs
    with pytest.raises(FileNotFoundError, match="nope.zip"):
        SB3Policy(run / "nope.zip")
    from agents.evaluate import learning_curves

    learning_curves([str(run)], ["pid"], tmp_path / "curves.png")
    assert (tmp_path / "curves.png").stat().st_size > 10_000
    env = ResidualWrapper(gym.make(cfg.eval_env_id, **cfg.eval_env_kwargs), cfg.residual)
    plain = gym.make(cfg.eval_env_id, **cfg.eval_env_kwargs)
    obs_w, _ = env.reset(seed=5)
    obs_p, _ = plain.reset(seed=5)
    policy.reset()
    start = True
    for _ in range(100):
        a, _ = policy.model.predict(obs_w, deterministic=True)
        obs_w, _, _, _, info_w = env.step(a)
        u, _ = policy.predict(obs_p, None, np.array([start]), True)
        start = False
        obs_p, _, _, _, info_p = plain.step(u)
        assert info_p["state"] == info_w["state"]


def test_learning_curves_share_a_panel_only_on_the_same_held_out_episodes():
    from agents.evaluate import scenario_key

    a = {"eval_env_id": "E", "eval_seeds": [1], "eval_env_kwargs": {"history": 4}}
    b = {"eval_env_id": "E", "eval_seeds": [1], "eval_env_kwargs": {"privileged": True}}
    c = {"eval_env_id": "E", "eval_seeds": [1], "eval_env_kwargs": {"reference": "sine"}}
    d = {"eval_env_id": "E", "eval_seeds": [2], "eval_env_kwargs": {}}
    assert scenario_key(a) == scenario_key(b)  # observation options do not change the task
    assert len({scenario_key(x) for x in (a, c, d)}) == 3


@pytest.mark.parametrize("kw", [KW, {"history": 2}, {"include_coil_resistance": True}])
def test_magnified_errors_are_tanh_of_gain_times_error_of_each_measurement(kw):
    gain = 50.0
    env = ResidualWrapper(
        gym.make("PneumoActuatorRandomized-v1", **kw), {"base": "fuzzy_i", "error_gain": gain}
    )
    n_plain = env.env.observation_space.shape[0]
    history = kw.get("history", 0)
    assert env.observation_space.shape == (n_plain + 2 + history,)
    obs, _ = env.reset(seed=2)
    for _ in range(40):
        obs, *_ = env.step(np.zeros(1, np.float32))
    plain = obs[:n_plain]
    start = 4 + (2 if kw.get("include_coil_resistance") else 0)
    measured = np.r_[plain[0], plain[start : start + history]]
    np.testing.assert_allclose(obs[n_plain + 1 :], np.tanh(gain * (plain[1] - measured)), atol=1e-6)
    assert obs[n_plain] == pytest.approx(env._u_base[0])
    # the composed harness policy builds the same observation from the plain one
    seen = []

    class Spy(ZeroModel):
        def predict(self, o, state=None, episode_start=None, deterministic=True):
            seen.append(np.asarray(o))
            return super().predict(o, state, episode_start, deterministic)

    policy = ResidualPolicy(Spy(), env.config, kw)
    policy.predict(plain, None, np.array([False]))
    np.testing.assert_allclose(seen[0][n_plain + 1 :], obs[n_plain + 1 :], atol=1e-6)
    with pytest.raises(ValueError, match="error_gain=-1"):
        ResidualConfig(error_gain=-1)


def test_merge_keeps_shared_baseline_rows_once_and_rejects_disagreeing_ones(tmp_path):
    from agents.evaluate import COLUMNS, merge

    def folder(name, rows):
        d = tmp_path / name
        d.mkdir()
        keys = ["policy", "seed", "plant"] + [k for k, _ in COLUMNS]
        lines = [",".join(keys)] + [",".join(str(r[k]) for k in keys) for r in rows]
        (d / "per_seed.csv").write_text("\n".join(lines) + "\n")
        (d / "comparison.md").write_text(f"# t\n\nCommand: `evaluate {name}`\n")
        return d

    def row(policy, seed, plant, err):
        metrics = dict.fromkeys((k for k, _ in COLUMNS), 1.0)
        return {
            "policy": policy,
            "seed": seed,
            "plant": plant,
            **metrics,
            "mean_rel_error_pct": err,
        }

    a = folder("a", [row("pid", 0, "randomised", 0.4), row("A", 0, "randomised", 0.3)])
    b = folder("b", [row("pid", 0, "randomised", 0.4), row("B", 0, "randomised", 0.2)])
    text = merge([a, b], tmp_path / "out")
    assert "`evaluate a`" in text and "`evaluate b`" in text
    assert len((tmp_path / "out" / "per_seed.csv").read_text().splitlines()) == 4  # pid once
    # policies scored on different seeds: the table says how many, the per-seed rows which
    d = folder("d", [row("pid", 1, "randomised", 0.6), row("A", 1, "randomised", 0.1)])
    text = merge([a, b, d], tmp_path / "out3")
    assert "| pid | 2 | 0.5 ± 0.1 |" in text and "| B | 1 | 0.2 |" in text
    assert "| mean rel. error (4.1) [%] | seed 0 | seed 1 |" in text
    assert "| B | 0.2 |  |" in text  # B has no seed-1 episode
    c = folder("c", [row("pid", 0, "randomised", 0.5)])
    with pytest.raises(ValueError, match="differs"):
        merge([a, c], tmp_path / "out2")


def test_batched_residual_label_and_apply_reproduce_any_duty_at_scale_two():
    """At scale 2 every duty in [-1, 1] is a residual in [-1, 1] away from every base duty:
    apply(label(u)) == u to float32 rounding (1e-6), including the corners u = ±1 from
    u_base = ∓1. At scale 0.5 a duty further than 0.5 from the base is clipped to the
    nearest reachable one, u_base ± 0.5 (the student's reachable set)."""
    from agents.residual import BatchedResidual

    venv = gym.make_vec("PneumoActuatorRandomized-v1", num_envs=5, **KW).unwrapped
    obs, _ = venv.reset(seed=[1, 2, 3, 4, 5])
    res = BatchedResidual(ResidualConfig(base="resistance_feedforward", scale=2.0), venv)
    x = res.observe(obs)
    assert x.shape == (5, obs.shape[1] + res.extra_inputs)
    u_base = x[:, obs.shape[1]].astype(np.float64)
    res._u_base = np.array([[-1.0], [1.0], [0.3], [0.0], [-0.2]])  # corners and inner points
    duty = np.array([[1.0], [-1.0], [-0.7], [0.25], [0.9]])
    np.testing.assert_allclose(res.apply(res.label(duty)), duty, atol=1e-6)
    assert np.all(np.abs(res.label(duty)) <= 1.0)
    half = BatchedResidual(ResidualConfig(base="resistance_feedforward", scale=0.5), venv)
    half._u_base = np.array([[0.0], [0.0], [0.0], [0.0], [0.0]])
    far = np.array([[1.0], [-1.0], [0.2], [0.6], [-0.45]])
    np.testing.assert_allclose(half.apply(half.label(far)), [[0.5], [-0.5], [0.2], [0.5], [-0.45]],
                               atol=1e-6)  # fmt: skip
    assert np.all(np.isfinite(u_base)) and np.all(np.abs(u_base) <= 1.0)
    venv.close()


def test_batched_residual_matches_the_wrapper_step_for_step_across_episode_ends():
    """Three envs stepped as one native vector env through :class:`BatchedResidual` observe
    exactly what three :class:`ResidualWrapper` envs with the same seeds observe, for the
    same residual actions, over 50 steps of 20-step episodes (two same-step autoresets
    each): the base controller (PID, whose integrator and previous error are memory) starts
    each new episode afresh in both (1e-6)."""
    from gymnasium.vector import AutoresetMode

    from agents.residual import BatchedResidual

    kw = {**KW, "episode_steps": 20, "max_episode_steps": 20}
    config = ResidualConfig(base="pid", scale=0.3)
    venv = gym.make_vec("PneumoActuatorRandomized-v1", num_envs=3,
                        autoreset_mode=AutoresetMode.SAME_STEP, **kw).unwrapped  # fmt: skip
    obs, _ = venv.reset(seed=[11, 12, 13])
    res = BatchedResidual(config, venv)
    singles = [ResidualWrapper(gym.make("PneumoActuatorRandomized-v1", **kw), config)
               for _ in range(3)]  # fmt: skip
    single_obs = [env.reset(seed=11 + i)[0] for i, env in enumerate(singles)]
    rng = np.random.default_rng(0)
    ends = 0
    for _ in range(50):
        x = res.observe(obs)
        np.testing.assert_allclose(x, np.array(single_obs), atol=1e-6)
        a = rng.uniform(-1.0, 1.0, (3, 1)).astype(np.float32)  # as the wrapper receives it
        obs, _, term, trunc, _ = venv.step(res.apply(a))
        res.ended(term | trunc)
        ends += int((term | trunc).sum())
        for i, env in enumerate(singles):
            single_obs[i], _, t, tr, _ = env.step(a[i])
            if t or tr:
                single_obs[i], _ = env.reset()
    assert ends == 6
    venv.close()
