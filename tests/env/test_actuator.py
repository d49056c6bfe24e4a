"""Behaviour of the single env: determinism, copies, actions, observations, info, render."""

from __future__ import annotations

import copy
import pickle

import gymnasium as gym
import numpy as np
import pytest

from pneumo_env.envs import PneumoActuatorEnv
from pneumo_env.envs.observation import ObservationLayout
from pneumo_env.physics import layout as L
from pneumo_env.randomization import TRAINING


@pytest.mark.parametrize("env_id", ["PneumoActuator-v1", "PneumoActuatorRandomized-v1"])
def test_same_seed_same_rollout_different_seed_differs(env_id: str, rollout) -> None:
    a = rollout(gym.make(env_id), seed=3, n=60)
    b = rollout(gym.make(env_id), seed=3, n=60)
    c = rollout(gym.make(env_id), seed=4, n=60)
    for key in a:
        np.testing.assert_array_equal(a[key], b[key])
    assert not np.array_equal(a["obs"], c["obs"])


def test_reset_without_seed_continues_the_generator() -> None:
    env = gym.make("PneumoActuator-v1")
    first, _ = env.reset(seed=0)
    second, _ = env.reset()
    assert not np.array_equal(first, second)


@pytest.mark.parametrize("clone", [copy.deepcopy, lambda e: pickle.loads(pickle.dumps(e))])
def test_copy_mid_episode_continues_identically(clone) -> None:
    env = gym.make("PneumoActuatorRandomized-v1", sensor_noise_std=0.01, history=2)
    rng = np.random.default_rng(0)
    env.reset(seed=11)
    for _ in range(30):
        env.step(rng.uniform(-1, 1, 1).astype(np.float32))
    twin = clone(env)
    actions = rng.uniform(-1, 1, (40, 1)).astype(np.float32)
    for a in actions:
        o1, r1, te1, tr1, i1 = env.step(a)
        o2, r2, te2, tr2, i2 = twin.step(a)
        np.testing.assert_array_equal(o1, o2)
        assert (r1, te1, tr1) == (r2, te2, tr2)
        assert i1["state"] == i2["state"]


@pytest.mark.parametrize(
    ("mode", "wild", "tame"),
    [
        ("signed", [5.0], [1.0]),
        ("signed", [-3.0], [-1.0]),
        ("two_channel", [2.0, -1.0], [1.0, 0.0]),
        ("two_channel", [-0.5, 7.0], [0.0, 1.0]),
    ],
)
def test_out_of_range_actions_act_clipped(mode: str, wild: list, tame: list) -> None:
    envs = [PneumoActuatorEnv(action_mode=mode) for _ in range(2)]
    for env in envs:
        env.reset(seed=5)
    for _ in range(10):
        o1, r1, *_, i1 = envs[0].step(np.array(wild, np.float32))
        o2, r2, *_, i2 = envs[1].step(np.array(tame, np.float32))
        np.testing.assert_array_equal(o1, o2)
        assert r1 == r2 and i1["state"] == i2["state"]
        assert envs[0].observation_space.contains(o1)


@pytest.mark.parametrize("mode", ["signed", "two_channel"])
def test_nan_action_raises(mode: str) -> None:
    env = PneumoActuatorEnv(action_mode=mode)
    env.reset(seed=0)
    bad = np.full(env.action_space.shape, np.nan, np.float32)
    with pytest.raises(ValueError, match="NaN"):
        env.step(bad)


def test_wrong_action_shape_raises() -> None:
    env = PneumoActuatorEnv()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(3, np.float32))


def test_signed_action_drives_one_valve() -> None:
    env = PneumoActuatorEnv()
    env.reset(seed=0, options={"initial_position": 0.5})
    _, _, _, _, info = env.step(np.array([0.6], np.float32))
    assert info["duties"] == {"supply": pytest.approx(0.6), "exhaust": 0.0}
    _, _, _, _, info = env.step(np.array([-0.3], np.float32))
    assert info["duties"] == {"supply": 0.0, "exhaust": pytest.approx(0.3)}


def test_supply_raises_and_exhaust_lowers_the_piston() -> None:
    env = PneumoActuatorEnv()
    _, info = env.reset(seed=0, options={"initial_position": 0.5})
    x0 = info["state"]["piston_position_m"]
    for _ in range(10):
        *_, info = env.step(np.array([1.0], np.float32))
    assert info["state"]["piston_position_m"] > x0
    assert info["openings"]["supply"] + info["openings"]["exhaust"] <= 1
    for _ in range(40):
        *_, info = env.step(np.array([-1.0], np.float32))
    assert info["state"]["piston_position_m"] < x0


def test_info_contents() -> None:
    env = PneumoActuatorEnv(randomization=TRAINING)
    _, info = env.reset(seed=2)
    assert set(info["state"]) == set(L.STATE_NAMES)
    params = info["episode_params"]
    for key in (
        "supply_coil_temperature_c",
        "exhaust_freewheel_diode",
        "supply_pressure_pa",
        "static_friction_n",
        "sensor_noise_std",
    ):
        assert key in params
    assert -20.0 <= params["supply_coil_temperature_c"] <= 120.0
    _, reward, _, _, info = env.step(np.array([1.0], np.float32))
    assert reward == pytest.approx(-sum(info["reward_terms"].values()))
    assert set(info["openings"]) == {"supply", "exhaust"}


def test_opening_is_charged() -> None:
    env = PneumoActuatorEnv(error_weight=0.0, duty_weight=0.0, opening_weight=2.0)
    env.reset(seed=0, options={"initial_position": 0.5})
    rewards, openings = [], []
    for _ in range(5):
        _, r, *_, info = env.step(np.array([1.0], np.float32))
        rewards.append(r)
        openings.append(sum(info["openings"].values()))
    assert sum(openings) >= 1
    np.testing.assert_allclose(rewards, -2.0 * np.array(openings))


def test_observation_options_stay_in_space() -> None:
    env = PneumoActuatorEnv(
        history=4,
        privileged=True,
        include_coil_resistance=True,
        sensor_noise_std=0.05,
        quantization_step=0.01,
        randomization="training",
        action_mode="two_channel",
    )
    obs, _ = env.reset(seed=1)
    rng = np.random.default_rng(1)
    for _ in range(50):
        assert env.observation_space.contains(obs)
        q = obs[0] / 0.01
        assert abs(q - round(q)) < 1e-3 or obs[0] in (-0.25, 1.25)
        obs, *_ = env.step(rng.uniform(-0.5, 1.5, 2).astype(np.float32))


def test_history_shifts() -> None:
    env = PneumoActuatorEnv(history=2)
    env.reset(seed=0)
    actions = [0.5, -0.25, 0.75]
    for a in actions:
        obs, *_ = env.step(np.array([a], np.float32))
    assert obs[3] == pytest.approx(0.75)  # previous action
    np.testing.assert_allclose(obs[6:8], [-0.25, 0.5])  # actions t-2, t-3


@pytest.mark.parametrize(
    "kw",
    [
        {},
        {"include_coil_resistance": True},
        {"action_mode": "two_channel"},
        {"action_mode": "two_channel", "include_coil_resistance": True},
    ],
)
def test_layout_position_history_indexes_the_previous_measured_position(kw) -> None:
    env = PneumoActuatorEnv(history=3, sensor_noise_std=0.01, **kw)
    start = env.observation_layout.position_history.start
    assert env.observation_layout == ObservationLayout.from_env_kwargs({"history": 3, **kw})
    np.testing.assert_array_equal(env.observation_space.low[start : start + 3], -0.25)
    obs, _ = env.reset(seed=1)
    for _ in range(4):
        prev = obs[0]
        obs, *_ = env.step(env.action_space.high * 0.6)
        assert obs[start] == prev  # the noisy measurement of step t-1, bit for bit


def test_reference_history_holds_the_past_references() -> None:
    """On a ramp reference r_k = 0.1 + 0.01 k the entries are r_{t-1} ... r_{t-3}, the first
    ones padded with r_0 before the episode's start; they come after every other entry
    (privileged included), bounded to [0, 1]; float32 of the float64 reference (1e-7)."""
    ref = 0.1 + 0.01 * np.arange(20)
    env = PneumoActuatorEnv(history=2, privileged=True, reference_history=3)
    layout = env.observation_layout
    assert layout.reference_history_slice == slice(layout.size - 3, layout.size)
    assert layout.reference_history_slice.start == layout.privileged_states.stop
    np.testing.assert_array_equal(env.observation_space.low[-3:], 0.0)
    np.testing.assert_array_equal(env.observation_space.high[-3:], 1.0)
    obs, _ = env.reset(seed=0, options={"reference": ref})
    np.testing.assert_allclose(obs[-3:], [0.1, 0.1, 0.1], atol=1e-7)
    for t in range(1, 6):
        obs, *_ = env.step(np.zeros(1, np.float32))
        assert obs[layout.reference] == pytest.approx(ref[t], abs=1e-7)
        expected = [ref[max(t - j, 0)] for j in (1, 2, 3)]
        np.testing.assert_allclose(obs[-3:], expected, atol=1e-7)


def test_supply_pressure_reading_is_exact_and_changes_nothing_else() -> None:
    """``include_supply_pressure`` appends (P_sup − P_atm)/(P_sup,0 − P_atm) of the episode's
    plant (float32 of it, 1e-6), constant within an episode, 1 on the nominal plant; it draws
    nothing, so the other entries and the rewards equal an env without it bit for bit."""
    kw = {"randomization": "default", "history": 2, "reference_history": 2}
    env = PneumoActuatorEnv(include_supply_pressure=True, **kw)
    plain = PneumoActuatorEnv(**kw)
    layout = env.observation_layout
    assert layout.supply_pressure_slice == slice(plain.observation_layout.size, layout.size)
    assert layout == ObservationLayout.from_env_kwargs({"include_supply_pressure": True, **kw})
    b = env.options.params
    readings = set()
    for seed in range(4):
        obs, info = env.reset(seed=seed)
        ref, _ = plain.reset(seed=seed)
        p_sup = info["episode_params"]["supply_pressure_pa"]
        assert 7.0e5 <= p_sup <= 8.5e5  # the default plant set's range
        expected = (p_sup - b.atmospheric_pressure_pa) / (
            b.supply_pressure_pa - b.atmospheric_pressure_pa
        )
        readings.add(round(expected, 6))
        for t in range(20):
            assert obs[-1] == pytest.approx(expected, abs=1e-6)
            np.testing.assert_array_equal(obs[:-1], ref)
            u = np.array([0.6 if t % 4 < 2 else -0.6], np.float32)
            obs, r, *_ = env.step(u)
            ref, r_plain, *_ = plain.step(u)
            assert r == r_plain
    assert len(readings) == 4  # every episode draws its own supply pressure
    nominal = PneumoActuatorEnv(include_supply_pressure=True)
    obs, _ = nominal.reset(seed=0)
    assert obs[-1] == pytest.approx(1.0, abs=1e-7)


def test_reset_options() -> None:
    env = PneumoActuatorEnv()
    obs, _ = env.reset(seed=0, options={"initial_position": 0.25, "reference": [0.6] * 10})
    assert obs[0] == pytest.approx(0.25) and obs[1] == pytest.approx(0.6)
    with pytest.raises(ValueError, match="bogus"):
        env.reset(options={"bogus": 1})


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"action_mode": "fancy"}, "action_mode"),
        ({"history": -1}, "history"),
        ({"reference_history": 1001}, "reference_history"),
        ({"initial_position": (0.8, 0.2)}, "initial_position"),
        ({"sensor_noise_std": -0.1}, "sensor_noise_std"),
        ({"opening_weight": -1.0}, "opening_weight"),
        ({"reference": "square_wave"}, "square_wave"),
        ({"randomization": {"coil_temp": (0, 1)}}, "coil_temp"),
        ({"params": {"supply": {"bogus_field": 1}}}, "bogus_field"),
        ({"render_mode": "ascii"}, "render_mode"),
    ],
)
def test_bad_arguments_name_the_field(kwargs: dict, field: str) -> None:
    with pytest.raises(ValueError, match=field):
        PneumoActuatorEnv(**kwargs)


def test_render_rgb_array() -> None:
    env = PneumoActuatorEnv(render_mode="rgb_array")
    env.reset(seed=0)
    for _ in range(20):
        env.step(np.array([0.5], np.float32))
    frame = env.render()
    assert frame.ndim == 3 and frame.shape[2] == 3 and frame.dtype == np.uint8
    env.close()


def _identification_reference(measured, duties, refs, window: int) -> np.ndarray:
    """The filter of ``kernels.update_identification`` written out in numpy, step by step."""
    from pneumo_env.envs.kernels import IDENT_EPS, IDENT_FREE

    lam, g = 1.0 - 1.0 / window, 1.0 / window
    dxs = d2s = dxe = d2e = ons = one = err = 0.0
    out = []
    for t in range(1, len(measured)):
        before, dm = measured[t - 1], measured[t] - measured[t - 1]
        ds, de = duties[t - 1]
        if IDENT_FREE[0] < before < IDENT_FREE[1]:
            dxs, d2s = lam * dxs + g * dm * ds, lam * d2s + g * ds * ds
            dxe, d2e = lam * dxe - g * dm * de, lam * d2e + g * de * de
        ons, one = lam * ons + g * (ds > 0), lam * one + g * (de > 0)
        err = lam * err + g * (refs[t] - measured[t])
        out.append([dxs / (d2s + IDENT_EPS), dxe / (d2e + IDENT_EPS), ons, one, err])
    return np.array(out)


def test_identification_filter_is_its_recursion_and_changes_nothing_else() -> None:
    """``identification_window`` appends the 5 entries of the long-window filter: they equal
    the recursion written out in numpy from the observed readings, duties and references
    (float32, 1e-6), start at 0 after every reset, and the filter draws nothing, so the other
    entries and the rewards equal an env without it bit for bit."""
    kw = {"randomization": "default", "history": 2, "sensor_noise_std": 0.002}
    env = PneumoActuatorEnv(identification_window=40, **kw)
    plain = PneumoActuatorEnv(**kw)
    layout = env.observation_layout
    assert layout.identification_slice == slice(plain.observation_layout.size, layout.size)
    assert layout == ObservationLayout.from_env_kwargs({"identification_window": 40, **kw})
    rng = np.random.default_rng(0)
    for seed in (1, 2):
        obs, _ = env.reset(seed=seed)
        ref, _ = plain.reset(seed=seed)
        np.testing.assert_array_equal(obs[layout.identification_slice], np.zeros(5))
        measured, refs, duties, seen = [obs[0]], [obs[1]], [], []
        for t in range(120):
            u = np.array([rng.uniform(-0.7, 0.7) if t % 10 < 6 else 0.0], np.float32)
            obs, r, *_ = env.step(u)
            ref, r_plain, *_ = plain.step(u)
            assert r == r_plain
            np.testing.assert_array_equal(obs[: plain.observation_layout.size], ref)
            duties.append((max(float(u[0]), 0.0), max(-float(u[0]), 0.0)))  # signed (6.1)-(6.2)
            measured.append(float(env._engine.measured[0]))  # float64 (obs[0] is float32)
            refs.append(env._engine.reference_now(0))
            seen.append(obs[layout.identification_slice])
        expected = _identification_reference(measured, duties, refs, 40)
        np.testing.assert_allclose(np.array(seen), expected, atol=1e-6, rtol=1e-6)
        assert expected[-1, 2] > 0.1 and expected[-1, 3] > 0.1  # both valves were driven


def test_identification_gains_see_the_supply_pressure() -> None:
    """The same open-loop pulse train away from the end stops on the nominal plant and on a
    plant with 5.2 bar instead of 8.2 bar supply: the fill gain drops with the supply
    pressure (less flow through the same orifice, (2.31)), by more than 20 %; the vent
    gain does not rise (the piston is vented from the same positions)."""
    from pneumo_env.params import PlantParams

    nominal = PlantParams()
    weak = nominal.replace(supply_pressure_pa=5.2e5)
    gains = []
    for params in (nominal, weak):
        env = PneumoActuatorEnv(params=params, identification_window=200)
        obs, _ = env.reset(seed=0, options={"initial_position": 0.5, "reference": [0.5] * 10})
        for _ in range(400):  # hold near mid-stroke with a bang-bang pulse per period
            u = 0.35 if obs[0] < 0.5 else -0.35
            obs, *_ = env.step(np.array([u], np.float32))
            assert 0.1 < obs[0] < 0.9
        gains.append(obs[env.observation_layout.identification_slice][:2])
    (fill_n, vent_n), (fill_w, vent_w) = gains
    assert fill_n > 0.0 and vent_n > 0.0
    assert fill_w < 0.8 * fill_n, (fill_w, fill_n)
    assert vent_w < 1.1 * vent_n, (vent_w, vent_n)
