"""PPO anchored to its start (agents/anchor.py): the penalty is exactly weight·|a − a⁰(obs)|
on the observation the action was taken on, across episode ends, and training with it runs."""

import numpy as np
import pytest

from agents.anchor import AnchorVecEnv
from agents.vec_env import NativeVecEnv
from pneumo_env.errors import UserError

ENV_ID = "PneumoActuatorRandomized-v1"


class LinearAnchor:
    """A stand-in policy: action = clip(obs[:, 0] − 0.3), a function of the observation."""

    def predict(self, obs, deterministic=True):
        assert deterministic
        return (obs[:, :1] - 0.3).astype(np.float32), None


def test_penalty_is_weight_times_deviation_from_the_anchor_on_the_acted_observation():
    """Against a twin env stepped with the same seed and actions (7-step episodes, so 3 episode
    ends in 20 steps): rewards differ by exactly weight·|clip(a) − clip(anchor(o_t))|, with o_t
    the observation the action was chosen on (after an episode's end the next episode's first
    one); observations and dones are identical; weight 0 changes nothing."""
    kwargs = {"max_episode_steps": 7}
    plain, wrapped, free = (NativeVecEnv(ENV_ID, 3, kwargs) for _ in range(3))
    anchored = AnchorVecEnv(wrapped, LinearAnchor(), 2.5)
    zero = AnchorVecEnv(free, LinearAnchor(), 0.0)
    for env in (plain, anchored, zero):
        env.seed(5)
    obs_p, obs_a = plain.reset(), anchored.reset()
    zero.reset()
    rng = np.random.default_rng(0)
    ends = 0
    for _ in range(20):
        np.testing.assert_array_equal(obs_p, obs_a)
        actions = rng.uniform(-1.3, 1.3, (3, 1)).astype(np.float32)  # some outside [-1, 1]
        expected = 2.5 * np.abs(np.clip(actions, -1, 1) - np.clip(obs_p[:, :1] - 0.3, -1, 1))
        plain.step_async(actions)
        anchored.step_async(actions)
        zero.step_async(actions)
        obs_p, r_p, d_p, _ = plain.step_wait()
        obs_a, r_a, d_a, info_a = anchored.step_wait()
        _, r_z, _, _ = zero.step_wait()
        np.testing.assert_array_equal(d_p, d_a)
        np.testing.assert_allclose(r_p - r_a, expected[:, 0], rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose([i["anchor_penalty"] for i in info_a], expected[:, 0], rtol=1e-6)
        np.testing.assert_array_equal(r_p, r_z)
        ends += int(d_p.sum())
    assert ends == 6  # 20 steps of 7-step episodes in 3 envs: two ends each


def test_a_weight_per_sub_env_penalises_each_sub_env_by_its_own():
    """Weights (0, 2.5, 1) on three sub-envs: each reward drops by its own weight times its
    deviation; the unweighted sub-env's reward is the plain env's."""
    plain, wrapped = NativeVecEnv(ENV_ID, 3, {}), NativeVecEnv(ENV_ID, 3, {})
    weights = np.array([0.0, 2.5, 1.0])
    anchored = AnchorVecEnv(wrapped, LinearAnchor(), list(weights))
    plain.seed(3)
    anchored.seed(3)
    obs, _ = plain.reset(), anchored.reset()
    rng = np.random.default_rng(1)
    for _ in range(5):
        actions = rng.uniform(-1.0, 1.0, (3, 1)).astype(np.float32)
        deviation = np.abs(actions[:, 0] - np.clip(obs[:, 0] - 0.3, -1, 1))
        plain.step_async(actions)
        anchored.step_async(actions)
        obs, r_p, _, _ = plain.step_wait()
        _, r_a, _, _ = anchored.step_wait()
        np.testing.assert_allclose(r_p - r_a, weights * deviation, rtol=1e-6, atol=1e-6)
        assert r_p[0] == r_a[0]
        assert np.all(deviation[1:] > 0.0)  # the test would see a missing penalty


class WidthCheckingAnchor(LinearAnchor):
    """:class:`LinearAnchor` that refuses an observation wider than its own ``size``."""

    def __init__(self, size: int) -> None:
        self.size = size

    def predict(self, obs, deterministic=True):
        assert obs.shape[1] == self.size, obs.shape
        return super().predict(obs, deterministic)


def test_a_widened_learners_anchor_reads_only_its_own_leading_entries():
    """The learner observes the identification filter (5 trailing entries) the anchor never
    saw: with ``inputs`` the anchor gets exactly the plain observation's entries, and the
    penalty equals the one computed on the env without the filter (same seed and actions)."""
    narrow, wide = (
        NativeVecEnv(ENV_ID, 2, {}),
        NativeVecEnv(ENV_ID, 2, {"identification_window": 9}),
    )
    size = narrow.observation_space.shape[0]
    assert wide.observation_space.shape[0] == size + 5
    a_narrow = AnchorVecEnv(narrow, WidthCheckingAnchor(size), 1.5)
    a_wide = AnchorVecEnv(wide, WidthCheckingAnchor(size), 1.5, inputs=size)
    for env in (a_narrow, a_wide):
        env.seed(2)
    o_n, o_w = a_narrow.reset(), a_wide.reset()
    rng = np.random.default_rng(3)
    for _ in range(6):
        np.testing.assert_array_equal(o_n, o_w[:, :size])
        actions = rng.uniform(-1.0, 1.0, (2, 1)).astype(np.float32)
        a_narrow.step_async(actions)
        a_wide.step_async(actions)
        o_n, r_n, _, i_n = a_narrow.step_wait()
        o_w, r_w, _, i_w = a_wide.step_wait()
        np.testing.assert_array_equal(r_n, r_w)
        assert [i["anchor_penalty"] for i in i_n] == [i["anchor_penalty"] for i in i_w]
    with pytest.raises(ValueError, match=r"inputs=0 must be in \[1, "):
        AnchorVecEnv(NativeVecEnv(ENV_ID, 1, {}), LinearAnchor(), 1.0, inputs=0)


def test_bad_weight_and_config_are_errors(tmp_path):
    with pytest.raises(ValueError, match="weight"):
        AnchorVecEnv(NativeVecEnv(ENV_ID, 1, {}), LinearAnchor(), -1.0)
    with pytest.raises(ValueError, match=r"one per sub-env \(2\)"):
        AnchorVecEnv(NativeVecEnv(ENV_ID, 2, {}), LinearAnchor(), [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="finite numbers >= 0"):
        AnchorVecEnv(NativeVecEnv(ENV_ID, 2, {}), LinearAnchor(), [1.0, float("nan")])
    from tests.agents.test_train import _method

    with pytest.raises(UserError, match="anchor_weight.*init_from"):
        _method(tmp_path, "x", anchor_weight=1.0)
    with pytest.raises(UserError, match="anchor_weight"):
        _method(tmp_path, "x", anchor_weight=-0.5)
    groups = [{"n_envs": 1, "anchor_weight": 2.0}, {"n_envs": 1}]
    with pytest.raises(UserError, match=r"anchor_weight=\[2.0, 0.0\].*needs init_from"):
        _method(tmp_path, "x", env_groups=groups)  # a group's anchor needs a start too
    with pytest.raises(UserError, match=r"env_groups\[1\].anchor_weight"):
        _method(tmp_path, "x", env_groups=[{"n_envs": 1}, {"n_envs": 1, "anchor_weight": -1}])
    start = str(tmp_path / "start.zip")
    open(start, "wb").close()  # init_from is checked to be a file, not loaded, here
    cfg = _method(tmp_path, "x", init_from=start, anchor_weight=4.0, env_groups=groups)
    assert cfg.anchor_weights() == [2.0, 4.0]  # a group's weight replaces the top-level one
    assert _method(tmp_path, "x", init_from=start, anchor_weight=4.0).anchor_weights() == [4.0] * 2


@pytest.mark.slow
def test_anchored_training_stays_nearer_its_start(tmp_path):
    """From one saved model, a short PPO run with a strong anchor ends nearer the start's
    actions than the same run without it (same seed, same steps), and its run saves and
    reloads like any other."""
    from stable_baselines3 import PPO

    from tests.agents.test_train import _method

    first = train_run(tmp_path, "first")
    start = str(first / "model.zip")
    long = {"total_timesteps": 1024, "eval_every": 1024, "algo_kwargs": {"learning_rate": 3e-3}}
    free = train_run(tmp_path, "free", init_from=start, **long)
    held = train_run(tmp_path, "held", init_from=start, anchor_weight=50.0, **long)
    obs = NativeVecEnv(ENV_ID, 64, {}).reset()
    a0 = PPO.load(start, device="cpu").predict(obs, deterministic=True)[0]
    a_free = PPO.load(free / "model.zip", device="cpu").predict(obs, deterministic=True)[0]
    a_held = PPO.load(held / "model.zip", device="cpu").predict(obs, deterministic=True)[0]
    moved_free, moved_held = np.abs(a_free - a0).mean(), np.abs(a_held - a0).mean()
    assert moved_free > 0.0
    assert moved_held < 0.5 * moved_free, (moved_held, moved_free)
    assert _method(tmp_path, "cfg", init_from=start, anchor_weight=50.0).anchor_weight == 50.0


def train_run(tmp_path, name, **fields):
    from agents.train import train
    from tests.agents.test_train import _method

    return train(_method(tmp_path, name, **fields))
