"""The batched controllers give bit for bit the per-row controllers' actions.

Three references: ``data/reference_actions.npz`` (the actions of the per-row code of commit
64b1dec on seeded observation sequences, explicit configs), :mod:`per_row_reference` (a copy
of that code) on fresh random sequences and configs, and rows run one by one (a batch is its
rows side by side). Exact means equal float32 bit patterns (``-0.0`` differs from ``0.0``).
"""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

from baselines import CONTROLLERS, config_from_dict, make_policy
from baselines.fuzzy import FuzzyConfig, FuzzyInference, FuzzyMap
from pneumo_env.envs.observation import ObservationLayout

HERE = Path(__file__).parent


def load_reference():
    """tests/baselines/per_row_reference.py (the per-row code before batching)."""
    spec = importlib.util.spec_from_file_location(
        "per_row_reference", HERE / "per_row_reference.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


REF = load_reference()
ROW_CONTROLLERS = REF.ROW_CONTROLLERS
DATA = np.load(HERE / "data" / "reference_actions.npz")
META = json.loads(str(DATA["meta"]))
CASES = list(enumerate(META["cases"]))


def bits(a: np.ndarray) -> np.ndarray:
    """float32 bit patterns, so that 0.0 and -0.0 (and NaN payloads) compare as different."""
    return np.ascontiguousarray(a, dtype=np.float32).view(np.uint32)


def build(case: dict, reference: bool = False):
    layout = ObservationLayout.from_env_kwargs(case["env_kwargs"])
    entry = CONTROLLERS[case["name"]]  # (policy class, config class, ...)
    controller_cls, config_cls = entry[0], entry[1]
    config = config_from_dict(config_cls, case["config"])
    if reference:
        return ROW_CONTROLLERS[case["name"]](config, layout, case["sample_time_s"])
    return controller_cls(config).use(layout, case["sample_time_s"])


def run(policy, obs: np.ndarray, rows: np.ndarray, starts, given, single: bool = False):
    """Actions (steps, max rows) of ``policy`` on a recorded sequence (NaN where no row)."""
    acts = np.full(obs.shape[:2], np.nan, dtype=np.float32)
    for k, m in enumerate(rows):
        flags = starts[k, :m] if given[k] else None
        if single:
            a, _ = policy.predict(obs[k, 0], None, flags, True)
            assert a.shape == (1,) and a.dtype == np.float32
            acts[k, 0] = a[0]
        else:
            a, _ = policy.predict(obs[k, :m], None, flags, True)
            assert a.shape == (m, 1) and a.dtype == np.float32
            acts[k, :m] = a[:, 0]
    return acts


def recorded(c: int, plan: str, size: int):
    obs = DATA[f"{plan}_obs"][..., :size]
    key = f"c{c}_{plan}"
    return (
        obs,
        DATA[f"{plan}_rows"],
        DATA[f"{key}_starts"],
        DATA[f"{key}_given"],
        DATA[f"{key}_act"],
    )


@pytest.mark.parametrize("c,case", CASES, ids=[f"{i}-{c['name']}" for i, c in CASES])
@pytest.mark.parametrize("plan", META["plans"])
def test_batched_equals_recorded_per_row_actions(c: int, case: dict, plan: str) -> None:
    policy = build(case)
    obs, rows, starts, given, expected = recorded(c, plan, policy.layout.size)
    assert np.array_equal(bits(run(policy, obs, rows, starts, given)), bits(expected))
    if plan == "n1":  # single observations, shape (obs_dim,), give the same
        policy.reset()
        one = run(policy, obs, rows, starts, given, single=True)
        assert np.array_equal(bits(one), bits(expected))


@pytest.mark.parametrize("c,case", CASES[::3], ids=[f"{i}-{c['name']}" for i, c in CASES[::3]])
def test_reference_copy_equals_recording(c: int, case: dict) -> None:
    """The private per-row copy is the recorded code (so the random tests below test it)."""
    policy = build(case, reference=True)
    obs, rows, starts, given, expected = recorded(c, "n3", policy.layout.size)
    assert np.array_equal(bits(run(policy, obs, rows, starts, given)), bits(expected))


def random_config(name: str, rng: np.random.Generator) -> dict:
    """A valid config with every branch reachable (saturation, dead band, schedules)."""
    integral = {
        "tolerance": float(rng.uniform(0.0, 0.01)),
        "outer_limit": float(rng.uniform(0.02, 0.3)),
        "gain_supply": float(rng.choice([0.0, rng.uniform(1, 300)])),
        "gain_exhaust": float(rng.uniform(0, 300)),
    }
    if name == "pid":
        return {
            "gain_supply": float(rng.uniform(0, 40)),
            "gain_exhaust": float(rng.uniform(0, 40)),
            "derivative_time_supply_s": float(rng.choice([0.0, rng.uniform(0, 0.1)])),
            "derivative_time_exhaust_s": float(rng.uniform(0, 0.1)),
            "deadband": float(rng.choice([0.0, rng.uniform(0, 0.01)])),
            "integral": integral,
        }
    if name == "fuzzy_i":
        lo = float(rng.uniform(0.001, 0.01))
        return {
            "e_zero": float(rng.uniform(0.003, 0.03)),
            "e_medium": sorted(float(v) for v in (lo, lo + rng.uniform(0.005, 0.04), 0.09)),
            "e_big": [0.02, float(rng.uniform(0.03, 0.12))],
            "u_medium": [10.0, float(rng.uniform(12, 30)), 35.0],
            "exhaust_output_scale": float(rng.uniform(0.8, 1.25)),
            "e_range": float(rng.uniform(0.03, 0.15)),
            "map_errors": int(rng.choice([0, 7, 25])),
            "map_positions": int(rng.choice([2, 11])),
            "integral": integral,
        }
    cfg = {
        "supply_feedforward": [float(v) for v in rng.uniform(-0.3, 0.4, rng.integers(1, 5))],
        "exhaust_feedforward": [float(v) for v in rng.uniform(-0.3, 0.4, rng.integers(1, 5))],
        "feedforward_scale": float(rng.uniform(0, 2)),
        "gain_supply": float(rng.uniform(0, 30)),
        "gain_exhaust": float(rng.uniform(0, 30)),
        "deadband": float(rng.choice([0.0, rng.uniform(0, 0.01)])),
    }
    if name in ("gain_scheduled", "resistance_feedforward"):
        cfg["gain_slope_supply"] = float(rng.uniform(-5, 5))
        cfg["gain_slope_exhaust"] = float(rng.uniform(-5, 5))
    if name == "resistance_feedforward":
        cfg["resistance_slope_supply"] = float(rng.uniform(-2, 2))
        cfg["resistance_slope_exhaust"] = float(rng.uniform(-2, 2))
    return cfg


def random_sequence(rng: np.random.Generator, steps: int, rows: int, size: int) -> np.ndarray:
    """Observations with errors in every regime, including exact zeros and sign changes."""
    obs = rng.uniform(-1.0, 1.0, (steps, rows, size)).astype(np.float32)
    r = rng.uniform(0, 1, rows)
    y = rng.uniform(0, 1, rows)
    for k in range(steps):
        r = np.where(rng.uniform(size=rows) < 0.05, rng.uniform(0, 1, rows), r)
        step = rng.choice([0.001, 0.01, 0.05, 0.3], rows) * rng.normal(size=rows)
        y = np.clip(y + 0.3 * (r - y) + step * (rng.uniform(size=rows) < 0.5), -0.05, 1.05)
        y = np.where(rng.uniform(size=rows) < 0.03, r, y)
        obs[k, :, 0], obs[k, :, 1], obs[k, :, 2] = y, r, r - y
    if size >= 6:  # the coil-resistance pair, where the layout has it
        obs[..., 4:6] = rng.uniform(0.7, 1.5, (steps, rows, 2))
    return obs


@pytest.mark.parametrize("name", sorted(ROW_CONTROLLERS))
@pytest.mark.parametrize("seed", [0, 1])
def test_batched_equals_per_row_reference_on_random_configs(name: str, seed: int) -> None:
    rng = np.random.default_rng([seed, sorted(ROW_CONTROLLERS).index(name)])
    env_kwargs = {"include_coil_resistance": True, "history": 1} if seed else {}
    if name == "resistance_feedforward":
        env_kwargs["include_coil_resistance"] = True
    for _ in range(3):
        case = {
            "name": name,
            "config": random_config(name, rng),
            "env_kwargs": env_kwargs,
            "sample_time_s": float(rng.choice([0.02, 0.01])),
        }
        new, ref = build(case), build(case, reference=True)
        for rows in (1, 2, 5, 17, 64):
            obs = random_sequence(rng, 60, rows, new.layout.size)
            starts = rng.uniform(size=(60, rows)) < 0.05
            given = rng.uniform(size=60) < 0.8
            plan = np.full(60, rows)
            a_new = run(new, obs, plan, starts, given)
            a_ref = run(ref, obs, plan, starts, given)
            assert np.array_equal(bits(a_new), bits(a_ref)), case


@pytest.mark.parametrize("name", sorted(ROW_CONTROLLERS))
def test_closed_loop_on_the_vector_env_equals_per_row_reference(name: str) -> None:
    """Randomised plants, the batched controller in the loop, random extra episode starts."""
    rng = np.random.default_rng(7)
    kwargs = {"include_coil_resistance": True} if name == "resistance_feedforward" else {}
    env = gym.make_vec("PneumoActuatorRandomized-v1", num_envs=5, **kwargs)
    case = {"name": name, "config": {}, "env_kwargs": kwargs, "sample_time_s": 0.02}
    new, ref = build(case).bind(env), build(case, reference=True)
    obs, _ = env.reset(seed=11)
    starts = np.ones(5, dtype=bool)
    for _ in range(150):
        a_new, _ = new.predict(obs, None, starts, True)
        a_ref, _ = ref.predict(obs, None, starts, True)
        assert np.array_equal(bits(a_new), bits(a_ref))
        obs, _, term, trunc, _ = env.step(a_new)
        starts = term | trunc | (rng.uniform(size=5) < 0.02)
    env.close()


@pytest.mark.parametrize("name", sorted(ROW_CONTROLLERS))
def test_a_batch_is_its_rows_side_by_side(name: str) -> None:
    """Each row of a batch equals that row run alone; a start resets only its row."""
    rng = np.random.default_rng(3)
    case = {
        "name": name,
        "config": random_config(name, rng),
        "env_kwargs": {"include_coil_resistance": True},
        "sample_time_s": 0.02,
    }
    obs = random_sequence(rng, 80, 4, 6)
    starts = rng.uniform(size=(80, 4)) < 0.1
    starts[0] = True
    batch = run(build(case), obs, np.full(80, 4), starts, np.ones(80, bool))
    for i in range(4):
        alone = run(build(case), obs[:, i : i + 1], np.ones(80, int), starts[:, i : i + 1],
                    np.ones(80, bool))  # fmt: skip
        assert np.array_equal(bits(batch[:, i]), bits(alone[:, 0])), i


def test_episode_start_must_have_one_entry_per_row(classic_name: str) -> None:
    dim = 6 if classic_name == "resistance_feedforward" else 4
    with pytest.raises(ValueError, match="episode_start has 2 entries for 3"):
        make_policy(classic_name).predict(np.zeros((3, dim)), None, np.array([True, False]))


@pytest.mark.parametrize("c", [0, 1])
def test_fuzzy_inference_and_map_equal_recorded_points(c: int) -> None:
    cfg = config_from_dict(FuzzyConfig, META["fuzzy"][c])
    inference = FuzzyInference(cfg)
    points = DATA[f"fuzzy{c}_points"]
    e, y = points[:, 0], points[:, 1]
    # To 1e-12 duty, not bit for bit: numpy's SIMD sums and matmul round the centroid's
    # area and moment differently on AVX2 and AVX-512 CPUs (1-2 ulp, 2e-16, measured).
    tol = {"rtol": 0.0, "atol": 1e-12}
    np.testing.assert_allclose(inference.outputs(e, y), DATA[f"fuzzy{c}_exact"], **tol)
    scalar = [inference.output(a, b) for a, b in points[:40]]
    np.testing.assert_allclose(scalar, DATA[f"fuzzy{c}_exact"][:40], **tol)
    m = FuzzyMap(inference, 25, 11)
    np.testing.assert_allclose(m.values, DATA[f"fuzzy{c}_map_values"], **tol)
    np.testing.assert_allclose([m.output(a, b) for a, b in points], DATA[f"fuzzy{c}_map"], **tol)


def test_fuzzy_exact_batch_equals_reference_points() -> None:
    """Batches of every size give each point's own single-point result (incl. e = 0)."""
    rng = np.random.default_rng(5)
    for _ in range(3):
        cfg = config_from_dict(FuzzyConfig, random_config("fuzzy_i", rng))
        new, ref = FuzzyInference(cfg), REF.RowInference(cfg)
        for n in (1, 3, 64):
            e = rng.uniform(-0.15, 0.15, n) * (rng.uniform(size=n) < 0.9)
            y = rng.uniform(-0.1, 1.1, n)
            assert np.array_equal(
                new.outputs(e, y), [ref.output(a, b) for a, b in zip(e, y, strict=True)]
            )
        n_e, n_y = int(rng.integers(2, 30)), int(rng.integers(2, 12))
        assert np.array_equal(FuzzyMap(new, n_e, n_y).values, REF.RowMap(ref, n_e, n_y).values)


def test_fuzzy_map_rejects_nan() -> None:
    m = FuzzyMap(FuzzyInference(FuzzyConfig()), 5, 3)
    with pytest.raises(ValueError, match="NaN"):
        m.output(float("nan"), 0.5)
