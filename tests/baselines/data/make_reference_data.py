"""Record the per-row controllers' and the per-candidate oracle's actions for the batching tests.

Run with the package of commit 64b1dec (the last per-row implementation) first on the path:

    git -C <repo> archive 64b1dec | tar -x -C /tmp/before
    PYTHONPATH=/tmp/before python tests/baselines/data/make_reference_data.py

It writes ``reference_actions.npz`` beside this file: seeded observation sequences (batches of
1, 3 and 6 rows, a batch that changes size, random episode starts), the explicit configs (the
tuned YAML files are not used), and the actions the controllers of that commit returned; the
fuzzy inference at random points and its maps; and the oracle's chosen duty with the true
plant state and reference of every period of three short episodes, with each episode's plant
parameters as ``PlantParams.to_dict()`` (not the parameter vector, whose layout may grow).
Only the public API of that commit is used, plus the oracle's private ``_state`` and ``_p``
(its inputs).
"""

from __future__ import annotations

import json
from pathlib import Path

import gymnasium as gym
import numpy as np

import pneumo_env  # noqa: F401  (registers the IDs)
from baselines import CONTROLLERS, config_from_dict
from baselines.fuzzy import FuzzyConfig, FuzzyInference, FuzzyMap
from baselines.oracle import OracleConfig, OracleController
from pneumo_env.envs.observation import ObservationLayout
from pneumo_env.params import PlantParams

OUT = Path(__file__).with_name("reference_actions.npz")
STEPS = 200
TUNED_LIKE_FUZZY = {
    "e_zero": 0.0132,
    "e_medium": [0.00504, 0.04869, 0.06792],
    "e_big": [0.03415, 0.10241],
    "y_big": [0.28694, 0.93582],
    "u_zero": 9.15805,
    "u_medium": [12.21538, 18.08145, 33.85],
    "u_big": [17.48364, 58.73007],
    "exhaust_output_scale": 1.51603,
    "integral": {
        "tolerance": 0.00288,
        "outer_limit": 0.12556,
        "gain_supply": 9.74888,
        "gain_exhaust": 8.57409,
    },
}
CASES = [
    ("pid", {}, {}, 0.02),
    (
        "pid",
        {
            "gain_supply": 8.0,
            "gain_exhaust": 6.0,
            "derivative_time_supply_s": 0.02,
            "derivative_time_exhaust_s": 0.01,
            "deadband": 0.004,
            "integral": {
                "tolerance": 0.003,
                "outer_limit": 0.1,
                "gain_supply": 30.0,
                "gain_exhaust": 25.0,
            },
        },
        {"history": 2, "privileged": True},
        0.01,
    ),
    (
        "pid",
        {
            "gain_supply": 40.0,
            "gain_exhaust": 30.0,
            "derivative_time_supply_s": 0.05,
            "integral": {"outer_limit": 0.3, "gain_supply": 200.0, "gain_exhaust": 150.0},
        },
        {},
        0.02,
    ),
    ("fuzzy_i", {}, {}, 0.02),
    ("fuzzy_i", {"map_errors": 0}, {}, 0.02),
    (
        "fuzzy_i",
        {**TUNED_LIKE_FUZZY, "e_range": 0.1, "map_errors": 49, "map_positions": 21},
        {"include_coil_resistance": True},
        0.02,
    ),
    ("fuzzy_i", {**TUNED_LIKE_FUZZY, "map_errors": 0}, {"history": 1}, 0.02),
    ("p_feedforward", {}, {}, 0.02),
    (
        "p_feedforward",
        {
            "supply_feedforward": [0.2, 0.1, -0.01, 0.003],
            "exhaust_feedforward": [0.3],
            "feedforward_scale": 0.9,
            "gain_supply": 2.0,
            "gain_exhaust": 9.0,
            "deadband": 0.003,
        },
        {"history": 3},
        0.02,
    ),
    (
        "gain_scheduled",
        {
            "gain_slope_supply": 0.5,
            "gain_slope_exhaust": -0.8,
            "gain_supply": 3.0,
            "gain_exhaust": 7.0,
        },
        {},
        0.02,
    ),
    ("gain_scheduled", {"gain_slope_supply": 3.0, "gain_slope_exhaust": -4.0}, {}, 0.02),
    ("resistance_feedforward", {}, {"include_coil_resistance": True}, 0.02),
    (
        "resistance_feedforward",
        {
            "resistance_slope_supply": 0.5,
            "resistance_slope_exhaust": -0.3,
            "gain_slope_supply": 0.4,
            "gain_slope_exhaust": 0.2,
            "deadband": 0.0,
        },
        {"include_coil_resistance": True, "history": 1, "privileged": True},
        0.02,
    ),
]
ROW_PLANS = {"n1": [1] * STEPS, "n3": [3] * STEPS, "n6": [6] * STEPS}
ROW_PLANS["resize"] = [3] * 70 + [5] * 70 + [3] * 60
ORACLE_RUNS = [
    ("PneumoActuator-v1", 0, {}),
    ("PneumoActuatorRandomized-v1", 3, {}),
    (
        "PneumoActuator-v1",
        5,
        {
            "candidates": [0.0, -0.3, -0.25, 0.22, 0.25, 0.28, 0.3, 0.5, 1.0, -1.0, 0.25],
            "horizon": 5,
            "hold_periods": 2,
            "opening_weight": 0.05,
        },
    ),
]
ORACLE_PERIODS = 150


def observation_sequence(
    rng: np.random.Generator, rows: list[int], layout: ObservationLayout
) -> np.ndarray:
    """(steps, max rows, obs size) float32: reference steps (large and 1-4 % small ones), a
    lagging noisy position, sometimes exactly on the reference or a little off the stroke."""
    n, steps = max(rows), len(rows)
    # entries the controllers must not read: coarse random values (they compress well)
    obs = (rng.integers(-8, 9, (steps, n, layout.size)) / 8.0).astype(np.float32)
    r = rng.uniform(0.05, 0.95, n)
    y = rng.uniform(0.0, 1.0, n)
    lag = rng.uniform(0.05, 0.5, n)
    rho = rng.uniform(0.8, 1.4, (n, 2))
    for k in range(steps):
        big = rng.uniform(size=n) < 0.02
        small = rng.uniform(size=n) < 0.04
        r = np.where(big, rng.uniform(0.05, 0.95, n), r)
        r = np.where(small, np.clip(r + rng.uniform(-0.04, 0.04, n), 0.0, 1.0), r)
        y = y + lag * (r - y) + rng.normal(0.0, 0.003, n)
        y = np.where(rng.uniform(size=n) < 0.02, r, y)
        y = np.clip(y, -0.03, 1.03)
        obs[k, :, layout.position] = y
        obs[k, :, layout.reference] = r
        obs[k, :, layout.error] = r - y
        if layout.include_coil_resistance:
            obs[k, :, layout.coil_resistance] = rho + rng.normal(0.0, 0.01, (n, 2))
    return obs


BANK_LAYOUT = ObservationLayout(include_coil_resistance=True, history=3, privileged=True)
"""Every case reads the first ``layout.size`` entries of one observation bank per row plan."""


def record_controllers(rng: np.random.Generator, out: dict[str, np.ndarray]) -> list[dict]:
    for plan, rows in ROW_PLANS.items():
        out[f"{plan}_obs"] = observation_sequence(rng, rows, BANK_LAYOUT)
        out[f"{plan}_rows"] = np.array(rows)
    meta = []
    for c, (name, cfg, env_kwargs, t_s) in enumerate(CASES):
        layout = ObservationLayout.from_env_kwargs(env_kwargs)
        controller_cls, config_cls = CONTROLLERS[name]
        for plan, rows in ROW_PLANS.items():
            policy = controller_cls(config_from_dict(config_cls, cfg)).use(layout, t_s)
            obs = out[f"{plan}_obs"][..., : layout.size]
            n = obs.shape[1]
            starts = rng.uniform(size=(len(rows), n)) < 0.03
            starts[0] = True
            given = rng.uniform(size=len(rows)) < 0.7
            given[0] = True
            acts = np.full((len(rows), n), np.nan, dtype=np.float32)
            for k, m in enumerate(rows):
                a, _ = policy.predict(obs[k, :m], None, starts[k, :m] if given[k] else None)
                acts[k, :m] = a[:, 0]
            key = f"c{c}_{plan}"
            out[f"{key}_starts"], out[f"{key}_given"], out[f"{key}_act"] = starts, given, acts
        meta.append({"name": name, "config": cfg, "env_kwargs": env_kwargs, "sample_time_s": t_s})
    return meta


FUZZY_CONFIGS = ({}, TUNED_LIKE_FUZZY)


def record_fuzzy(rng: np.random.Generator, out: dict[str, np.ndarray]) -> None:
    for c, cfg in enumerate(FUZZY_CONFIGS):
        inference = FuzzyInference(config_from_dict(FuzzyConfig, cfg))
        points = np.column_stack([rng.uniform(-0.15, 0.15, 400), rng.uniform(-0.05, 1.05, 400)])
        points[:20, 0] = 0.0
        out[f"fuzzy{c}_points"] = points
        out[f"fuzzy{c}_exact"] = np.array([inference.output(e, y) for e, y in points])
        m = FuzzyMap(inference, 25, 11)
        out[f"fuzzy{c}_map_values"] = m.values
        out[f"fuzzy{c}_map"] = np.array([m.output(e, y) for e, y in points])


def record_oracle(out: dict[str, np.ndarray]) -> list[dict]:
    meta = []
    for o, (env_id, seed, cfg) in enumerate(ORACLE_RUNS):
        env = gym.make(env_id, disable_env_checker=True)
        oracle = OracleController(config_from_dict(OracleConfig, cfg))
        oracle.bind(env)
        obs, info = env.reset(seed=seed)
        oracle.reset()
        oracle.observe(env, info)
        params = env.unwrapped.params
        as_json = json.loads(json.dumps(params.to_dict()))
        p = PlantParams.from_dict(as_json).to_array()  # the dict gives back the same vector
        states, refs, duties = [], [], []
        for k in range(ORACLE_PERIODS):
            assert env.unwrapped.params is params and np.array_equal(oracle._p, p)
            states.append(oracle._state.copy())
            refs.append(obs[1])
            action, _ = oracle.predict(obs, None, np.array([k == 0]), True)
            duties.append(action[0])
            obs, _, _, _, info = env.step(action)
            oracle.observe(env, info)
        env.close()
        out[f"oracle{o}_state"] = np.array(states)
        out[f"oracle{o}_reference"] = np.array(refs, dtype=np.float32)
        out[f"oracle{o}_duty"] = np.array(duties, dtype=np.float32)
        meta.append({"env_id": env_id, "seed": seed, "config": cfg, "params": as_json})
    return meta


def main() -> None:
    rng = np.random.default_rng(20240611)
    out: dict[str, np.ndarray] = {}
    meta = {"cases": record_controllers(rng, out), "plans": list(ROW_PLANS)}
    meta["fuzzy"] = list(FUZZY_CONFIGS)
    record_fuzzy(rng, out)
    meta["oracle"] = record_oracle(out)
    out["meta"] = np.array(json.dumps(meta))
    np.savez_compressed(OUT, **out)
    print(f"wrote {OUT} ({OUT.stat().st_size / 1e3:.0f} kB)")


if __name__ == "__main__":
    main()
