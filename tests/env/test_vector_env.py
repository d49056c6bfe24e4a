"""The batched vector env equals N single envs step for step, autoreset included."""

from __future__ import annotations

import pickle

import gymnasium as gym
import numpy as np
import pytest

from pneumo_env.envs.vector import PneumoActuatorVectorEnv


@pytest.mark.parametrize("env_id", ["PneumoActuator-v1", "PneumoActuatorRandomized-v1"])
def test_vector_equals_single_envs(env_id: str) -> None:
    n, horizon, steps = 4, 9, 30
    kwargs = {"sensor_noise_std": 0.01, "history": 2}
    vec = gym.make_vec(env_id, num_envs=n, max_episode_steps=horizon, **kwargs)
    singles = [gym.make(env_id, max_episode_steps=horizon, **kwargs) for _ in range(n)]
    vobs, _ = vec.reset(seed=100)
    sobs = np.array([env.reset(seed=100 + i)[0] for i, env in enumerate(singles)])
    np.testing.assert_array_equal(vobs, sobs)
    rng = np.random.default_rng(0)
    done = np.zeros(n, bool)
    saw_autoreset = False
    for _ in range(steps):
        actions = rng.uniform(-1, 1, (n, 1)).astype(np.float32)
        vobs, vrew, vterm, vtrunc, vinfo = vec.step(actions)
        for i, env in enumerate(singles):
            if done[i]:  # NEXT_STEP autoreset: this step resets, reward 0
                obs, _ = env.reset()
                rew, term, trunc = 0.0, False, False
                saw_autoreset = True
            else:
                obs, rew, term, trunc, info = env.step(actions[i])
                assert vinfo["state"]["piston_position_m"][i] == info["state"]["piston_position_m"]
                assert vinfo["openings"]["supply"][i] == info["openings"]["supply"]
            np.testing.assert_array_equal(vobs[i], obs)
            assert vrew[i] == rew and vterm[i] == term and vtrunc[i] == trunc
            done[i] = term or trunc
    assert saw_autoreset


def test_vector_spaces_and_pickle() -> None:
    vec = PneumoActuatorVectorEnv(3, max_episode_steps=20, action_mode="two_channel")
    assert vec.action_space.shape == (3, 2)
    obs, info = vec.reset(seed=[1, 2, 3])
    assert vec.observation_space.contains(obs)
    assert info["episode_params"]["supply_pressure_pa"].shape == (3,)
    vec.step(vec.action_space.sample())
    twin = pickle.loads(pickle.dumps(vec))
    a = np.full((3, 2), 0.4, np.float32)
    np.testing.assert_array_equal(vec.step(a)[0], twin.step(a)[0])


def test_vector_bad_arguments() -> None:
    with pytest.raises(ValueError, match="num_envs"):
        PneumoActuatorVectorEnv(0)
    with pytest.raises(TypeError, match="bogus"):
        PneumoActuatorVectorEnv(2, bogus=1)
    with pytest.raises(ValueError, match="NaN"):
        vec = PneumoActuatorVectorEnv(2)
        vec.reset(seed=0)
        vec.step(np.array([[0.1], [np.nan]], np.float32))


def test_native_vector_equals_gymnasium_sync_vector() -> None:
    n, horizon = 3, 6
    native = gym.make_vec("PneumoActuatorRandomized-v1", num_envs=n, max_episode_steps=horizon)
    sync = gym.make_vec(
        "PneumoActuatorRandomized-v1",
        num_envs=n,
        vectorization_mode="sync",
        max_episode_steps=horizon,
    )
    np.testing.assert_array_equal(native.reset(seed=7)[0], sync.reset(seed=7)[0])
    rng = np.random.default_rng(3)
    for _ in range(20):
        a = rng.uniform(-1.5, 1.5, (n, 1)).astype(np.float32)
        for x, y in zip(native.step(a)[:4], sync.step(a)[:4], strict=True):
            np.testing.assert_array_equal(x, y)


def _sync_and_native(env_id: str, n: int, horizon: int, **kwargs: object) -> tuple:
    native = gym.make_vec(env_id, num_envs=n, max_episode_steps=horizon, **kwargs)
    sync = gym.make_vec(
        env_id, num_envs=n, vectorization_mode="sync", max_episode_steps=horizon, **kwargs
    )
    return native, sync


def _assert_same_info(a: dict, b: dict) -> None:
    assert set(a) == set(b)
    for key, value in a.items():
        if isinstance(value, dict):
            _assert_same_info(value, b[key])
        else:
            assert np.asarray(value).dtype == np.asarray(b[key]).dtype, key
            np.testing.assert_array_equal(value, b[key], err_msg=key)


@pytest.mark.parametrize(
    ("env_id", "kwargs"),
    [
        ("PneumoActuator-v1", {}),
        (
            "PneumoActuatorRandomized-v1",
            {
                "history": 3,
                "privileged": True,
                "include_coil_resistance": True,
                "reference_history": 2,
                "sensor_noise_std": 0.02,
                "quantization_step": 0.002,
            },
        ),
        ("PneumoActuatorRandomized-v1", {"action_mode": "two_channel", "history": 1}),
        ("PneumoActuatorRandomized-v1", {"identification_window": 3, "sensor_noise_std": 0.01}),
    ],
)
def test_native_info_and_options_equal_sync_vector(env_id: str, kwargs: dict) -> None:
    """Every observation option, and the info in Gymnasium's vector convention (with masks)."""
    n, horizon = 3, 5
    native, sync = _sync_and_native(env_id, n, horizon, **kwargs)
    (o1, i1), (o2, i2) = native.reset(seed=21), sync.reset(seed=21)
    np.testing.assert_array_equal(o1, o2)
    _assert_same_info(i1, i2)
    rng = np.random.default_rng(4)
    shape = native.action_space.shape
    for _ in range(13):
        a = rng.uniform(-1.5, 1.5, shape).astype(np.float32)
        r1, r2 = native.step(a), sync.step(a)
        for x, y in zip(r1[:4], r2[:4], strict=True):
            np.testing.assert_array_equal(x, y)
        _assert_same_info(r1[4], r2[4])


def test_nan_action_of_a_resetting_sub_env_is_ignored() -> None:
    vec = PneumoActuatorVectorEnv(2, max_episode_steps=1)
    vec.reset(seed=0)
    _, _, _, truncated, _ = vec.step(np.zeros((2, 1), np.float32))
    assert truncated.all()
    obs, reward, *_ = vec.step(np.full((2, 1), np.nan, np.float32))  # both autoreset
    assert np.all(reward == 0.0) and np.all(np.isfinite(obs))


def test_vector_render_rgb_array() -> None:
    vec = PneumoActuatorVectorEnv(2, max_episode_steps=50, render_mode="rgb_array")
    vec.reset(seed=0)
    for _ in range(5):
        vec.step(np.full((2, 1), 0.5, np.float32))
    frames = vec.render()
    assert len(frames) == 2 and frames[0].ndim == 3 and frames[0].dtype == np.uint8
    assert len(vec._render_logs[0]) == 6  # the reset and five steps
    vec.close()


@pytest.mark.parametrize("kwargs", [{}, {"history": 2, "sensor_noise_std": 0.01}])
def test_same_step_autoreset_equals_sync_vector(kwargs: dict) -> None:
    """SAME_STEP: the ending step returns the next episode's first observation, with the
    final observation and info in ``final_obs``/``final_info``, as ``SyncVectorEnv`` does."""
    from gymnasium.vector import AutoresetMode

    n, horizon = 3, 4
    env_id = "PneumoActuatorRandomized-v1"
    native = gym.make_vec(
        env_id, num_envs=n, max_episode_steps=horizon, autoreset_mode="SameStep", **kwargs
    )
    sync = gym.make_vec(
        env_id,
        num_envs=n,
        vectorization_mode="sync",
        max_episode_steps=horizon,
        vector_kwargs={"autoreset_mode": AutoresetMode.SAME_STEP},
        **kwargs,
    )
    assert native.metadata["autoreset_mode"] == AutoresetMode.SAME_STEP
    (o1, i1), (o2, i2) = native.reset(seed=5), sync.reset(seed=5)
    np.testing.assert_array_equal(o1, o2)
    _assert_same_info(i1, i2)
    rng = np.random.default_rng(6)
    ended = 0
    for _ in range(11):
        a = rng.uniform(-1, 1, (n, 1)).astype(np.float32)
        r1, r2 = native.step(a), sync.step(a)
        for x, y in zip(r1[:4], r2[:4], strict=True):
            np.testing.assert_array_equal(x, y)
        info1, info2 = dict(r1[4]), dict(r2[4])
        if "final_obs" in info2:
            ended += 1
            f1, f2 = info1.pop("final_obs"), info2.pop("final_obs")
            np.testing.assert_array_equal(info1.pop("_final_obs"), info2.pop("_final_obs"))
            for x, y in zip(f1, f2, strict=True):
                assert (x is None and y is None) or np.array_equal(x, y)
            _assert_same_info(info1.pop("final_info"), info2.pop("final_info"))
            info1.pop("_final_info"), info2.pop("_final_info")
        _assert_same_info(info1, info2)
    assert ended >= 2  # the horizon was crossed at least twice


@pytest.mark.parametrize(
    ("mode", "shape"),
    [
        ("signed", (1, 4)),  # transposed
        ("signed", (2, 2)),  # N/2 × 2
        ("signed", (4,)),  # flat
        ("signed", (4, 1, 1)),
        ("two_channel", (2, 4)),  # transposed
        ("two_channel", (8,)),
        ("two_channel", (4, 1)),
    ],
)
def test_wrongly_shaped_actions_are_rejected_like_sync_vector(mode: str, shape: tuple) -> None:
    """Exactly the batched action space's shape (num_envs, action_dim) is accepted; today's
    reshaping into the wrong sub-envs' duties is gone. ``SyncVectorEnv`` raises as well."""
    native, sync = _sync_and_native("PneumoActuator-v1", 4, 10, action_mode=mode)
    native.reset(seed=0)
    sync.reset(seed=0)
    bad = np.full(shape, 0.5, np.float32)
    with pytest.raises(ValueError, match=r"does not match the action space \(4, "):
        native.step(bad)
    with pytest.raises((ValueError, AssertionError, IndexError)):
        sync.step(bad)
    good = np.full(native.action_space.shape, 0.5, np.float32)
    np.testing.assert_array_equal(native.step(good)[0], sync.step(good)[0])


@pytest.mark.parametrize("action", ["0.5", True, None, [["a"]] * 2])
def test_non_numeric_actions_are_rejected(action: object) -> None:
    vec = PneumoActuatorVectorEnv(2)
    vec.reset(seed=0)
    with pytest.raises(TypeError, match="must be an array of shape"):
        vec.step(action)


def test_step_before_reset_raises_reset_needed() -> None:
    """As Gymnasium's vector envs (and the single env) do, instead of stepping zeros."""
    vec = PneumoActuatorVectorEnv(2)
    with pytest.raises(gym.error.ResetNeeded):
        vec.step(np.zeros((2, 1), np.float32))
    from pneumo_env.envs import PneumoActuatorEnv

    with pytest.raises(gym.error.ResetNeeded):
        PneumoActuatorEnv().step(np.zeros(1, np.float32))


def test_nan_error_names_the_sub_env() -> None:
    vec = PneumoActuatorVectorEnv(3)
    vec.reset(seed=0)
    with pytest.raises(ValueError, match="sub-env 2 contains NaN"):
        vec.step(np.array([[0.1], [0.2], [np.nan]], np.float32))


def test_make_vec_passes_autoreset_mode_and_rejects_vector_kwargs() -> None:
    """Gymnasium itself refuses vector_kwargs/wrappers for any vector entry point; the
    keyword argument and the sync mode are the documented ways."""
    vec = gym.make_vec("PneumoActuator-v1", num_envs=2, autoreset_mode="SameStep")
    assert vec.unwrapped.autoreset_mode.value == "SameStep"
    with pytest.raises(gym.error.Error, match="vector_kwargs"):
        gym.make_vec("PneumoActuator-v1", num_envs=2, vector_kwargs={"copy": True})
    with pytest.raises(ValueError, match="autoreset_mode"):
        PneumoActuatorVectorEnv(2, autoreset_mode="Sometimes")
    wrapped = gym.make_vec(
        "PneumoActuator-v1",
        num_envs=2,
        vectorization_mode="sync",
        wrappers=[gym.wrappers.RecordEpisodeStatistics],
    )
    wrapped.reset(seed=0)
    wrapped.step(np.zeros((2, 1), np.float32))


def test_reset_options_per_sub_env() -> None:
    vec = PneumoActuatorVectorEnv(3, max_episode_steps=5)
    refs = [np.full(6, 0.2), np.full(9, 0.5), np.linspace(0, 1, 4)]
    obs, _ = vec.reset(seed=0, options={"reference": refs, "initial_position": [0.1, 0.4, 0.9]})
    np.testing.assert_allclose(obs[:, 1], [0.2, 0.5, 0.0])
    np.testing.assert_allclose(obs[:, 0], [0.1, 0.4, 0.9])
    for _ in range(3):
        obs, *_ = vec.step(np.zeros((3, 1), np.float32))
    np.testing.assert_allclose(obs[:, 1], [0.2, 0.5, 1.0])  # the third holds its last value
    obs, _ = vec.reset(seed=0, options={"reference": np.full(7, 0.3), "initial_position": 0.3})
    np.testing.assert_allclose(obs[:, 1], 0.3)
    with pytest.raises(ValueError, match="2 rows for 3 sub-envs"):
        vec.reset(options={"reference": refs[:2]})


def test_thread_count_does_not_change_the_numbers() -> None:
    """threads=1 runs the engine's fused serial kernel, 2 the prange plant step: same bits."""
    runs = []
    for threads in (1, 2):
        vec = PneumoActuatorVectorEnv(5, max_episode_steps=20, threads=threads, history=2,
                                      randomization="default")  # fmt: skip
        obs, _ = vec.reset(seed=3)
        rng = np.random.default_rng(9)
        out = [obs]
        for _ in range(45):
            obs, rew, _, trunc, info = vec.step(rng.uniform(-1, 1, (5, 1)).astype(np.float32))
            out += [
                obs,
                rew,
                trunc,
                info["openings"]["supply"],
                info["state"]["cylinder_pressure_pa"],
            ]
        runs.append(out)
    for a, b in zip(*runs, strict=True):
        np.testing.assert_array_equal(a, b)
    with pytest.raises(ValueError, match="threads=0 is outside the allowed range"):
        PneumoActuatorVectorEnv(2, threads=0)
