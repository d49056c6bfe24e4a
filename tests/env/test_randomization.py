"""Domain-randomisation config: validation, YAML, draws."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

from pneumo_env.feasibility import assess
from pneumo_env.params import PlantParams
from pneumo_env.randomization import (
    TRAINING,
    InfeasibleRandomizationError,
    RandomizationConfig,
    episode_summary,
    make_randomization,
)

ROOT = Path(__file__).resolve().parents[2]


def test_default_is_off() -> None:
    base = PlantParams()
    params, noise = RandomizationConfig().sample(np.random.default_rng(0), base)
    assert params is base and noise is None
    assert not RandomizationConfig().enabled


def test_training_is_the_default_plant_set_file() -> None:
    path = ROOT / "pneumo_env/configs/plant_sets/default.yaml"
    assert RandomizationConfig.from_yaml(path) == TRAINING == make_randomization("default")


def test_editing_the_plant_set_file_changes_the_registered_env(tmp_path, monkeypatch) -> None:
    """One source of truth: the registered ...Randomized IDs read plant set "default" from its
    file when the env is made."""
    import gymnasium as gym

    from pneumo_env import plant_sets

    edited = tmp_path / "default.yaml"
    edited.write_text("randomization:\n  supply_pressure_pa: [6.9e+5, 6.9e+5]\n")
    real = plant_sets.plant_set_file
    monkeypatch.setattr(
        plant_sets,
        "plant_set_file",
        lambda n: edited if plant_sets.canonical_plant_set(n) == "default" else real(n),
    )
    _, info = gym.make("PneumoActuatorRandomized-v1").reset(seed=0)
    assert info["episode_params"]["supply_pressure_pa"] == 6.9e5
    assert info["episode_params"]["supply_coil_temperature_c"] == pytest.approx(26.85)


@pytest.mark.parametrize("name", ["nominal", "default", "hot_coils", "cold_coils", "diode",
                                  "spread", "low_supply", "harsh"])  # fmt: skip
def test_every_plant_set_loads_and_draws_feasible_plants(name: str) -> None:
    from pneumo_env.plant_sets import PLANT_SETS, load_plant_set

    assert name in PLANT_SETS
    config = load_plant_set(name)
    assert config.enabled == (name != "nominal")
    for seed in range(20):
        params, _, verdict = config.sample_with_feasibility(
            np.random.default_rng(seed), PlantParams()
        )
        assert verdict.feasible


def test_unknown_plant_set_lists_the_valid_ones() -> None:
    with pytest.raises(ValueError, match="hot_coils"):
        make_randomization("hot_coil")


@pytest.mark.parametrize(
    ("data", "field"),
    [
        ({"supply_coil_temperature_c": (100.0, 20.0)}, "supply_coil_temperature_c"),
        ({"exhaust_coil_temperature_c": (-300.0, 20.0)}, "exhaust_coil_temperature_c"),
        ({"supply_pressure_pa": (9e5, 8e5)}, "supply_pressure_pa"),
        ({"friction_scale": (-1.0, 1.0)}, "friction_scale"),
        ({"supply_diode_probability": 1.5}, "supply_diode_probability"),
        ({"spring_preload_spread": 1.0}, "spring_preload_spread"),
        ({"coil_temperature": (0, 1)}, "coil_temperature"),
    ],
)
def test_bad_config_names_the_field(data: dict, field: str) -> None:
    with pytest.raises(ValueError, match=field):
        RandomizationConfig.from_dict(data)


def test_unknown_yaml_key(tmp_path) -> None:
    path = tmp_path / "r.yaml"
    path.write_text("randomization:\n  friction_scael: [0.5, 1.5]\n")
    with pytest.raises(ValueError, match="friction_scael"):
        make_randomization(str(path))


def test_draws_are_in_range_and_deterministic() -> None:
    base = PlantParams()
    draws = [TRAINING.sample(np.random.default_rng(s), base) for s in range(50)]
    again = TRAINING.sample(np.random.default_rng(0), base)
    assert draws[0] == again
    temps = [p.supply.coil_temperature_k - 273.15 for p, _ in draws]
    assert min(temps) >= -20.0 and max(temps) <= 120.0
    assert {p.exhaust.off_phase for p, _ in draws} == {"diode", "clamp"}
    pressures = [p.supply_pressure_pa for p, _ in draws]
    assert min(pressures) >= 7.0e5 and max(pressures) <= 8.5e5
    assert all(0.0 <= n <= 0.005 for _, n in draws)


# ---------------------------------------------------------------- feasibility of the draws
HARSH = dataclasses.replace(
    TRAINING,
    exhaust_coil_temperature_c=(90.0, 120.0),
    spring_preload_spread=0.15,
    coil_resistance_spread=0.15,
)
"""TRAINING with hot exhaust coils and wider spread: some draws are infeasible in both sets."""
NEVER = RandomizationConfig(exhaust_coil_temperature_c=(600.0, 700.0), max_draws=5)
"""R_c ≈ 3.6-4 R_0: no exhaust valve of either set opens inside the pressure range."""
SEEDS = range(150)


@pytest.mark.parametrize(
    ("data", "field"),
    [
        ({"infeasible": "skip"}, "infeasible"),
        ({"infeasible": None}, "infeasible"),
        ({"max_draws": 0}, "max_draws"),
        ({"max_draws": 2.5}, "max_draws"),
        ({"max_draws": True}, "max_draws"),
    ],
)
def test_bad_feasibility_policy_names_the_field(data: dict, field: str) -> None:
    with pytest.raises(ValueError, match=field):
        RandomizationConfig.from_dict(data)


def test_policy_alone_randomises_nothing() -> None:
    config = RandomizationConfig(infeasible="report", max_draws=3)
    assert not config.enabled
    base = PlantParams()
    assert config.sample(np.random.default_rng(0), base) == (base, None)


def test_redraw_never_keeps_an_infeasible_draw(plant_set: PlantParams) -> None:
    report = dataclasses.replace(HARSH, infeasible="report")
    verdicts = [
        report.sample_with_feasibility(np.random.default_rng(s), plant_set)[2] for s in SEEDS
    ]
    assert any(not f.feasible for f in verdicts)  # the check is not vacuous
    for s, first in zip(SEEDS, verdicts, strict=True):
        rng = np.random.default_rng(s)
        params, _, f = HARSH.sample_with_feasibility(rng, plant_set)
        assert f.feasible and f == assess(params)
        kept, _, g = report.sample_with_feasibility(np.random.default_rng(s), plant_set)
        assert g == first and g == assess(kept)
        # the redraw gives the report draw exactly when that one was feasible, and leaves the
        # generator where the report draw left it (the episode's later draws are unchanged)
        assert (params == kept) == first.feasible
        if first.feasible:
            again = np.random.default_rng(s)
            report.sample(again, plant_set)
            assert rng.random() == again.random()


def test_redraw_gives_up_with_a_clear_error(plant_set: PlantParams) -> None:
    with pytest.raises(InfeasibleRandomizationError, match=r"RandomizationConfig\(.*max_draws=5"):
        NEVER.sample(np.random.default_rng(0), plant_set)
    params, _, f = dataclasses.replace(NEVER, infeasible="report").sample_with_feasibility(
        np.random.default_rng(0), plant_set
    )
    assert not f.feasible
    assert not episode_summary(params, 0.0)["feasible"]


def test_summary_carries_the_verdict(plant_set: PlantParams) -> None:
    params, noise, f = HARSH.sample_with_feasibility(np.random.default_rng(1), plant_set)
    summary = episode_summary(params, noise)
    assert summary == episode_summary(params, noise, f)
    assert summary["feasible"] is f.feasible
    assert summary["reachable_position_low"] == f.position_low
    assert summary["reachable_position_high"] == f.position_high


def test_registered_env_never_hands_out_an_infeasible_plant(plant_set: PlantParams) -> None:
    env = gym.make("PneumoActuatorRandomized-v0", params=plant_set)
    for seed in SEEDS:
        _, info = env.reset(seed=seed)
        assert info["episode_params"]["feasible"] is True
        assert assess(env.unwrapped.params).feasible


@pytest.mark.parametrize("config", [TRAINING, HARSH], ids=["training", "harsh"])
def test_env_report_marks_and_redraw_replaces(plant_set: PlantParams, config) -> None:
    """``report`` marks exactly the infeasible first draws; ``redraw`` gives the same episode
    for every other seed."""
    redraw = gym.make("PneumoActuatorRandomized-v0", params=plant_set, randomization=config)
    report = gym.make(
        "PneumoActuatorRandomized-v0",
        params=plant_set,
        randomization=dataclasses.replace(config, infeasible="report"),
    )
    marked = 0
    for seed in SEEDS:
        obs_a, info_a = redraw.reset(seed=seed)
        obs_b, info_b = report.reset(seed=seed)
        kept = report.unwrapped.params
        feasible = info_b["episode_params"]["feasible"]
        assert feasible == assess(kept).feasible
        assert info_b["episode_params"]["reachable_position_low"] == assess(kept).position_low
        marked += not feasible
        same = info_a["episode_params"] == info_b["episode_params"]
        assert same == feasible
        if feasible:  # same plant, start and reference: the same rewards
            assert np.array_equal(obs_a, obs_b)
            for u in (0.6, 0.6, -0.4):
                action = np.array([u], np.float32)
                obs_a, reward_a, *_ = redraw.step(action)
                obs_b, reward_b, *_ = report.step(action)
                assert np.array_equal(obs_a, obs_b) and reward_a == reward_b
    if config is HARSH:
        assert marked > 0


MIX = {"mixture": [{"plant_set": "nominal", "weight": 1}, {"plant_set": "harsh", "weight": 3}]}


def test_a_mixture_draws_each_member_with_its_weight() -> None:
    """nominal (weight 1) keeps the 20 °C coils, harsh (weight 3) draws 60-120 °C: over 800
    episodes the nominal share is 1/4 within 4 binomial standard errors (±0.061)."""
    env = gym.make("PneumoActuatorRandomized-v1", randomization=MIX)
    hot = []
    for seed in range(800):
        _, info = env.reset(seed=seed)
        t = info["episode_params"]["supply_coil_temperature_c"]
        hot.append(t >= 60.0)
        assert info["episode_params"]["feasible"]
    share_nominal = 1.0 - np.mean(hot)
    assert abs(share_nominal - 0.25) < 4 * np.sqrt(0.25 * 0.75 / 800)
    env.close()


def test_a_mixture_is_seeded() -> None:
    m = make_randomization(MIX)
    draws = [m.sample(np.random.default_rng(7), PlantParams()) for _ in range(2)]
    assert draws[0][0] == draws[1][0] and draws[0][1] == draws[1][1]
    assert m.enabled and m.names == ("nominal", "harsh")
    np.testing.assert_allclose(m.probabilities, [0.25, 0.75])


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ({"mixture": []}, "non-empty list"),
        ({"mixture": ["default"], "extra": 1}, "no other key"),
        ({"mixture": [{"plant_set": "default", "weight": 0}]}, r"weights\[0\]=0"),
        ({"mixture": [{"plant_set": "default", "weight": float("nan")}]}, "allowed range"),
        ({"mixture": [{"plant_set": "default", "wieght": 1}]}, "unknown key"),
        ({"mixture": [{"weight": 1}]}, "exactly one of"),
        ({"mixture": [{"plant_set": "nope"}]}, "nope"),
        ({"mixture": [{"randomization": {"friction_scale": [2.0, 1.0]}}]}, "friction_scale"),
        ({"mixture": [{"randomization": {"mixture": ["default"]}}]}, "itself a mixture"),
    ],
)
def test_a_bad_mixture_is_refused_by_name(spec, message) -> None:
    with pytest.raises(ValueError, match=message):
        make_randomization(spec)
