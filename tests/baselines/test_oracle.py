"""The fast oracle search is exact: same plant periods, same costs, same choice.

References: ``data/reference_actions.npz`` (the per-candidate oracle of commit 64b1dec on three
short episodes: true state, parameters, reference and chosen duty of every period) and the old
oracle loop in :mod:`per_row_reference` (every candidate simulated over the whole horizon with
``step_period``) on fresh states, configs and envs.
"""

from __future__ import annotations

import importlib.util
import json
import re
from pathlib import Path

import gymnasium as gym
import numba
import numpy as np
import pytest

from baselines import config_from_dict
from baselines.lookahead import (
    _scratch,
    choose_parallel,
    choose_row,
    choose_serial,
    first_period_states,
    period,
)
from baselines.oracle import OracleConfig, OracleController
from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import N_TRACE_COLS, step_period

HERE = Path(__file__).parent
DATA = np.load(HERE / "data" / "reference_actions.npz")
META = json.loads(str(DATA["meta"]))
RUNS = list(enumerate(META["oracle"]))


def load_reference():
    spec = importlib.util.spec_from_file_location(
        "per_row_reference", HERE / "per_row_reference.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


REF = load_reference()


def recorded_run(o: int):
    """States, parameter vectors (rebuilt from the recorded PlantParams), references, duties."""
    states = DATA[f"oracle{o}_state"]
    p = PlantParams.from_dict(META["oracle"][o]["params"]).to_array()
    ps = np.ascontiguousarray(np.broadcast_to(p, (len(states), p.size)))
    return states, ps, DATA[f"oracle{o}_reference"], DATA[f"oracle{o}_duty"]


def full_costs(
    config: OracleConfig, y0: np.ndarray, p: np.ndarray, ref_m: float, rate_m: float = 0.0
) -> np.ndarray:
    """The old loop's J of every candidate (each simulated over the whole horizon)."""
    cands = REF.sorted_candidates(config)
    costs = np.empty(len(cands))
    c = config
    REF.lookahead_costs(y0, p, ref_m, cands, c.hold_periods, c.horizon, c.opening_weight, costs,
                        rate_m)  # fmt: skip
    return costs


def fast(config: OracleConfig, y0, p, ref_m, first: int = 0, prune: bool = True,
         rate_m: float = 0.0):  # fmt: skip
    """(choice, costs) of the fast search."""
    cands = REF.sorted_candidates(config)
    costs = np.empty(len(cands))
    c = config
    best = choose_row(y0, p, ref_m, rate_m, cands, c.hold_periods, c.horizon, c.opening_weight,
                      first, prune, costs)  # fmt: skip
    return best, costs


def test_period_is_step_period_bit_for_bit() -> None:
    """The resumable period with early termination off is the integrator's step_period."""
    rng = np.random.default_rng(0)
    scratch = _scratch()
    index = np.zeros(1, dtype=np.int64)
    checked = 0
    for o, _ in RUNS:
        states, ps, _, _ = recorded_run(o)
        for k in range(0, len(states), 5):
            y = states[k].copy()
            for ds, de in ((rng.uniform(), 0.0), (0.0, rng.uniform()), (1.0, 0.0), (0.0, 1.0),
                           (rng.uniform(), rng.uniform()), (0.0, 0.0)):  # fmt: skip
                ya, yb = y.copy(), y.copy()
                ca, cb = np.zeros(2, np.int64), np.zeros(2, np.int64)
                status = step_period(ya, ps[k], ds, de, ca, np.empty((0, N_TRACE_COLS)),
                                     np.zeros(1, np.int64))  # fmt: skip
                got = period(yb, ps[k], ds, de, 0, 0.0, 0, True, cb, 0.0, 0.0, np.inf, index, 1,
                             scratch)  # fmt: skip
                assert got == min(status, 0)
                assert np.array_equal(ya.view(np.int64), yb.view(np.int64))
                assert np.array_equal(ca, cb)
                y = ya  # walk on: states with plungers in flight, a moving piston
                checked += 1
    assert checked > 500


@pytest.mark.parametrize("o,run", RUNS, ids=[f"{r['env_id']}-{r['seed']}" for _, r in RUNS])
def test_choice_equals_recorded_oracle(o: int, run: dict) -> None:
    config = config_from_dict(OracleConfig, run["config"])
    cands = REF.sorted_candidates(config)
    states, ps, refs, duties = recorded_run(o)
    n = len(states)
    ref_m = refs.astype(np.float64) * ps[:, L.PC_X_CYL_MAX]
    rng = np.random.default_rng(o)
    c = config
    for first in (np.zeros(n, np.int64), rng.integers(0, len(cands), n)):
        chosen = np.empty(n, dtype=np.int64)
        choose_serial(states, ps, ref_m, np.zeros(n), cands, c.hold_periods, c.horizon,
                      c.opening_weight, first, chosen)  # fmt: skip
        assert np.array_equal(cands[chosen].astype(np.float32), duties)
    assert len(np.unique(duties)) >= 3  # the episodes hold, move and saturate


VARIANTS = [
    {"hold_periods": 2, "horizon": 5, "opening_weight": 0.0},
    {"horizon": 3, "opening_weight": 0.5},
    {"hold_periods": 3, "horizon": 3},
    {"candidates": (0.0, -0.0, 0.3, 0.3, -0.3, 0.2501, 0.25, 1.0, -1.0, 0.05), "horizon": 6},
    {"candidates": tuple(np.round(np.linspace(-1, 1, 101), 3).tolist()), "horizon": 4},
    {"candidates": (0.0,)},
]


def sample_states(step: int = 12):
    """(state, parameters, reference [m]) from the recorded episodes, some with a reference
    far away (large duties win)."""
    rng = np.random.default_rng(1)
    for o, _ in RUNS:
        states, ps, refs, _ = recorded_run(o)
        for k in range(0, len(states), step):
            ref_m = float(refs[k]) * ps[k, L.PC_X_CYL_MAX]
            if k % (3 * step) == 0:
                ref_m = float(rng.uniform(0, 1)) * ps[k, L.PC_X_CYL_MAX]
            yield states[k], ps[k], ref_m


@pytest.mark.parametrize("variant", [{}, *VARIANTS[3:5]])
def test_shared_on_phase_ends_period_1_in_each_candidates_own_state(variant: dict) -> None:
    """Forked from the shared on-phase, every candidate ends period 1 in the state (bits),
    opening count and status that its own step_period gives."""
    cands = REF.sorted_candidates(OracleConfig(**variant))
    m = len(cands)
    for y0, p, _ in sample_states(step=7):
        states = np.zeros((m, L.N_STATE))
        counts = np.zeros((m, 2), dtype=np.int64)
        status = np.zeros(m, dtype=np.int64)
        first_period_states(y0, p, cands, states, counts, status)
        for c in np.flatnonzero(cands != 0.0):
            y, n = y0.copy(), np.zeros(2, dtype=np.int64)
            u = float(cands[c])
            code = step_period(y, p, max(u, 0.0), max(-u, 0.0), n, np.empty((0, N_TRACE_COLS)),
                               np.zeros(1, np.int64))  # fmt: skip
            assert status[c] == min(code, 0)
            assert np.array_equal(states[c].view(np.int64), y.view(np.int64)), (c, u)
            assert np.array_equal(counts[c], n)


@pytest.mark.parametrize("variant", [{}, *VARIANTS])
def test_shared_on_phase_gives_every_candidates_cost_bit_for_bit(variant: dict) -> None:
    """Without early termination every J equals the full per-candidate simulation's."""
    config = OracleConfig(**variant)
    for y0, p, ref_m in sample_states(step=25):
        want = full_costs(config, y0, p, ref_m)
        best, got = fast(config, y0, p, ref_m, prune=False)
        assert np.array_equal(got.view(np.int64), want.view(np.int64))
        assert best == int(np.argmin(want))


@pytest.mark.parametrize("variant", [{}, *VARIANTS])
def test_early_termination_only_drops_candidates_that_lose(variant: dict) -> None:
    config = OracleConfig(**variant)
    rng = np.random.default_rng(2)
    n_cands = len(config.candidates)
    stopped = 0
    for y0, p, ref_m in sample_states(step=12):
        want = full_costs(config, y0, p, ref_m)
        best, got = fast(config, y0, p, ref_m, first=int(rng.integers(0, n_cands)))
        assert best == int(np.argmin(want))
        kept = np.isfinite(got)
        assert np.array_equal(got[kept], want[kept])  # complete costs are exact
        lose = want[~kept]  # each stopped one is worse, or ties from behind
        assert np.all((lose > want[best]) | ((lose == want[best]) & (np.flatnonzero(~kept) > best)))
        stopped += int((~kept).sum())
    if n_cands > 1:
        assert stopped > 0  # the saving happens


def test_parallel_rows_equal_serial_rows() -> None:
    states = np.concatenate([recorded_run(o)[0][::10] for o, _ in RUNS])
    ps = np.concatenate([recorded_run(o)[1][::10] for o, _ in RUNS])
    refs = np.concatenate([recorded_run(o)[2][::10] for o, _ in RUNS])
    ref_m = refs.astype(np.float64) * ps[:, L.PC_X_CYL_MAX]
    cands = REF.sorted_candidates(OracleConfig())
    first = np.random.default_rng(2).integers(0, len(cands), len(states))
    a, b = np.empty(len(states), np.int64), np.empty(len(states), np.int64)
    rates = np.random.default_rng(3).normal(0.0, 2e-4, len(states))  # ramps of ±0.5 stroke/s
    choose_serial(states, ps, ref_m, rates, cands, 1, 8, 0.02, first, a)
    choose_parallel(states, ps, ref_m, rates, cands, 1, 8, 0.02, first, b)
    assert np.array_equal(a, b)


THREADS = sorted({1, min(2, numba.config.NUMBA_NUM_THREADS)})


@pytest.mark.parametrize("threads", THREADS)
def test_batched_oracle_on_the_vector_env_equals_per_row_reference(threads: int) -> None:
    """observe() takes a vector env's state arrays and parameter list; each row's duty is the
    old oracle's for that sub-env's state (randomised plants, an autoreset inside)."""
    config = OracleConfig()
    previous = numba.get_num_threads()
    numba.set_num_threads(threads)
    env = gym.make_vec("PneumoActuatorRandomized-v1", num_envs=3, max_episode_steps=25)
    try:
        oracle = OracleController(config, parallel=threads > 1).bind(env)
        obs, info = env.reset(seed=4)
        starts = np.ones(3, dtype=bool)
        for _ in range(35):
            oracle.observe(env, info)
            action, _ = oracle.predict(obs, None, starts, True)
            assert action.shape == (3, 1) and action.dtype == np.float32
            for i in range(3):
                state = np.array([info["state"][name][i] for name in L.STATE_NAMES])
                p = env.params[i].to_array()
                assert action[i, 0] == REF.oracle_duty(config, state, p, obs[i, 1])
            obs, _, term, trunc, info = env.step(action)
            starts = term | trunc
    finally:
        env.close()
        numba.set_num_threads(previous)


def test_single_env_oracle_equals_per_row_reference() -> None:
    config = OracleConfig()
    env = gym.make("PneumoActuatorRandomized-v1", disable_env_checker=True)
    oracle = OracleController(config).bind(env)
    obs, info = env.reset(seed=8)
    for k in range(30):
        oracle.observe(env, info)
        action, _ = oracle.predict(obs, None, np.array([k == 0]), True)
        assert action.shape == (1,)
        state = np.array([info["state"][name] for name in L.STATE_NAMES])
        p = env.unwrapped.params.to_array()
        assert action[0] == REF.oracle_duty(config, state, p, obs[1])
        obs, _, _, _, info = env.step(action)
    env.close()


def test_observe_converts_each_sub_envs_parameters_once() -> None:
    env = gym.make_vec("PneumoActuatorRandomized-v1", num_envs=2)
    oracle = OracleController()
    _, info = env.reset(seed=0)
    oracle.observe(env, info)
    first = oracle._ps.copy()
    for i in range(2):
        assert np.array_equal(oracle._ps[i], env.params[i].to_array())
    assert not np.array_equal(first[0], first[1])  # randomised: each row its own plant
    _, info = env.reset(seed=1)
    oracle.observe(env, info)
    for i in range(2):
        assert np.array_equal(oracle._ps[i], env.params[i].to_array())
    assert oracle._states.shape == (2, L.N_STATE)
    env.close()


def test_plan_on_nominal_plans_with_the_base_parameters_and_the_true_state() -> None:
    """plan_on="nominal": every row plans on the env's base (unrandomised) parameters while
    reading each row's true state; on the randomised plant its choices then differ from the
    true-plant oracle's in some period (same states, other model), and a bad value is named."""
    from baselines.oracle import OracleConfig

    env = gym.make_vec("PneumoActuatorRandomized-v1", num_envs=2)
    true, nominal = OracleController(), OracleController(OracleConfig(plan_on="nominal"))
    obs, info = env.reset(seed=0)
    differ = 0
    for _ in range(40):
        for o in (true, nominal):
            o.observe(env, info)
        for i in range(2):
            assert np.array_equal(nominal._ps[i], env.unwrapped.base_params.to_array())
        np.testing.assert_array_equal(nominal._states, true._states)
        a_true, a_nom = true.predict(obs)[0], nominal.predict(obs)[0]
        differ += int(np.any(a_true != a_nom))
        obs, _, _, _, info = env.step(a_true)
    assert differ > 0
    env.close()
    with pytest.raises(ValueError, match="plan_on='estimated'"):
        OracleConfig(plan_on="estimated")


def test_plan_on_coils_plans_with_the_true_coils_and_the_base_rest() -> None:
    """plan_on="coils": each row plans on the base parameters with its own plant's coil
    temperatures and R_0 (what the resistance measurement gives), converted once per plant."""
    import dataclasses

    from baselines.oracle import OracleConfig

    env = gym.make_vec("PneumoActuatorRandomized-v1", num_envs=2)
    oracle = OracleController(OracleConfig(plan_on="coils"))
    _, info = env.reset(seed=3)
    oracle.observe(env, info)
    base = env.unwrapped.base_params
    for i, true in enumerate(env.params):
        expected = dataclasses.replace(
            base,
            supply=dataclasses.replace(
                base.supply, coil_temperature_k=true.supply.coil_temperature_k,
                coil_resistance_ohm=true.supply.coil_resistance_ohm,
            ),
            exhaust=dataclasses.replace(
                base.exhaust, coil_temperature_k=true.exhaust.coil_temperature_k,
                coil_resistance_ohm=true.exhaust.coil_resistance_ohm,
            ),
        )  # fmt: skip
        assert np.array_equal(oracle._ps[i], expected.to_array())
        assert not np.array_equal(oracle._ps[i], true.to_array())  # the rest stays nominal
    sources = list(oracle._sources)
    oracle.observe(env, info)
    assert all(a is b for a, b in zip(sources, oracle._sources, strict=True))  # cached
    env.close()


def test_observe_without_parameters_keeps_the_constructors() -> None:
    params = PlantParams()
    oracle = OracleController(params=params)
    info = {"state": {name: 0.0 for name in L.STATE_NAMES}}
    oracle.observe(object(), info)
    assert np.array_equal(oracle._ps[0], params.to_array())


def test_oracle_needs_observe_and_matching_rows() -> None:
    oracle = OracleController()
    obs = np.array([0.1, 0.2, 0.1, 0.0], np.float32)
    with pytest.raises(RuntimeError, match="observe"):
        oracle.predict(obs)
    info = {"state": {name: np.zeros(2) for name in L.STATE_NAMES}}
    oracle.observe(object(), info)
    with pytest.raises(ValueError, match="2 plant states for 3 rows"):
        oracle.predict(np.stack([obs] * 3))

    class TwoParams:
        params = [PlantParams()] * 3

    with pytest.raises(ValueError, match="3 entries for 2 plant states"):
        oracle.observe(TwoParams(), info)


FINE = (0.15, 0.40, 0.01)


def test_fine_band_adds_every_step_of_the_band_once_on_both_sides() -> None:
    grid = OracleConfig(fine_band=FINE).grid()
    band = np.round(np.arange(15, 41) / 100.0, 6)
    assert np.all(np.isin(band, grid)) and np.all(np.isin(-band, grid))
    assert np.all(np.isin(np.round(OracleConfig().candidates, 6), grid))  # the 0.05 grid stays
    assert len(grid) == len(np.unique(grid)) == 41 + 2 * 20  # 26 per side, 6 already there
    assert np.all(np.diff(grid) > 0)
    assert np.array_equal(OracleConfig().grid(), np.sort(OracleConfig().candidates))


@pytest.mark.parametrize(
    ("band", "message"),
    [
        ((0.15, 0.40), "must be empty or (lo, hi, step)"),
        ((0.3, 0.2, 0.01), "fine_band[1] (hi)=0.2 is outside the allowed range [0.3, 1]"),
        ((-0.1, 0.2, 0.01), "fine_band[0] (lo)=-0.1 is outside"),
        ((0.1, 0.2, 0.0), "fine_band[2] (step)=0.0 is outside"),
        ((0.1, 0.2, float("nan")), "fine_band[2] (step)"),
    ],
)
def test_bad_fine_band_is_an_error_naming_the_field(band: tuple, message: str) -> None:
    with pytest.raises(ValueError, match=re.escape(message)):
        OracleConfig(fine_band=band)


def test_fine_band_oracle_is_the_oracle_on_the_explicit_grid() -> None:
    """A fine band is only more candidates: the same duty every period as listing them
    (so the exactness tests above, which take any candidate set, cover it), and on a
    hold it does use duties between the 0.05 steps."""
    fine = OracleConfig(fine_band=FINE, opening_weight=0.01)
    listed = OracleConfig(candidates=tuple(fine.grid().tolist()), opening_weight=0.01)
    env = gym.make_vec("PneumoActuatorRandomized-v1", num_envs=3, max_episode_steps=60)
    a, b = OracleController(fine).bind(env), OracleController(listed).bind(env)
    obs, info = env.reset(seed=11)
    starts = np.ones(3, dtype=bool)
    duties = []
    for _ in range(60):
        a.observe(env, info)
        b.observe(env, info)
        ua, _ = a.predict(obs, None, starts, True)
        ub, _ = b.predict(obs, None, starts, True)
        assert np.array_equal(ua, ub)
        duties.append(ua[:, 0].astype(np.float64))
        obs, _, _, _, info = env.step(ua)
        starts[:] = False
    env.close()
    duties = np.abs(np.concatenate(duties))
    off_grid = np.abs(duties * 20 - np.round(duties * 20)) > 1e-4
    assert off_grid.any()  # a duty of the band that the 0.05 grid does not have


@pytest.mark.parametrize(
    ("group", "fields"),
    [
        ("coils", {"valve": ("coil_temperature_k", "coil_resistance_ohm")}),
        ("diodes", {"valve": ("off_phase",)}),
        ("valve_spread", {"valve": ("discharge_coefficient", "spring_preload_n")}),
        ("supply_pressure", {"plant": ("supply_pressure_pa",)}),
        ("friction", {"cylinder": ("static_friction_n", "coulomb_friction_n",
                                   "viscous_friction_n_s_per_m")}),
    ],
)  # fmt: skip
def test_plan_on_nominal_group_plans_with_the_truth_but_that_group(group, fields) -> None:
    """plan_on="nominal_<group>": each row plans on its own plant's parameters with that one
    group at the env's base value (harsh plant set: every group randomised, so the planned
    parameters differ from the true ones in some row)."""
    import dataclasses

    from baselines.oracle import OracleConfig

    env = gym.make_vec("PneumoActuatorRandomized-v1", num_envs=4, randomization="harsh")
    oracle = OracleController(OracleConfig(plan_on=f"nominal_{group}"))
    _, info = env.reset(seed=11)
    oracle.observe(env, info)
    base = env.unwrapped.base_params
    differs = []
    for i, true in enumerate(env.params):
        changes = {}
        for name in ("supply", "exhaust"):
            v = getattr(true, name)
            b = getattr(base, name)
            changes[name] = dataclasses.replace(
                v, **{f: getattr(b, f) for f in fields.get("valve", ())}
            )
        for f in fields.get("plant", ()):
            changes[f] = getattr(base, f)
        if "cylinder" in fields:
            changes["cylinder"] = dataclasses.replace(
                true.cylinder, **{f: getattr(base.cylinder, f) for f in fields["cylinder"]}
            )
        expected = dataclasses.replace(true, **changes)
        assert np.array_equal(oracle._ps[i], expected.to_array())
        differs.append(not np.array_equal(oracle._ps[i], true.to_array()))
    assert any(differs)
    env.close()


def test_every_repository_oracle_config_builds() -> None:
    """Each ``configs/oracle/*.yaml`` the docs run (``oracle:<file>``) is a valid oracle
    config for the v1 plant (a typo in a field or a ``plan_on`` value fails here, not after an
    evaluation has started)."""
    from pathlib import Path

    from baselines import make_policy

    files = sorted((Path(__file__).resolve().parents[2] / "configs" / "oracle").glob("*.yaml"))
    assert len(files) >= 8
    for f in files:
        assert isinstance(make_policy("oracle", f), OracleController), f


RAMP_VARIANTS = [{}, {"horizon": 2, "opening_weight": 0.01}, VARIANTS[0]]


@pytest.mark.parametrize("variant", RAMP_VARIANTS)
def test_ramp_costs_and_choice_equal_the_full_simulation(variant: dict) -> None:
    """With a reference rate the fast search is still exact: every J (no early termination)
    equals the full simulation's against r + k·rate, bit for bit, and the pruned choice is
    its first minimum; a rate of 0 gives the held reference's costs."""
    config = OracleConfig(**variant)
    rng = np.random.default_rng(5)
    moved = 0
    for y0, p, ref_m in sample_states(step=25):
        rate_m = float(rng.normal(0.0, 0.02)) * p[L.PC_X_CYL_MAX]  # ±2 % of stroke per period
        want = full_costs(config, y0, p, ref_m, rate_m)
        best, got = fast(config, y0, p, ref_m, prune=False, rate_m=rate_m)
        assert np.array_equal(got.view(np.int64), want.view(np.int64))
        assert best == int(np.argmin(want))
        pruned, _ = fast(config, y0, p, ref_m, first=int(rng.integers(0, len(want))),
                         rate_m=rate_m)  # fmt: skip
        assert pruned == best
        held = full_costs(config, y0, p, ref_m)
        assert np.array_equal(fast(config, y0, p, ref_m, prune=False, rate_m=0.0)[1], held)
        moved += int(np.argmin(held) != best)
    assert moved > 0  # the rate changes some choices


def test_minmod_rate_holds_steps_and_follows_ramps() -> None:
    from baselines.oracle import minmod

    a = np.array([0.02, 0.02, 0.1, 0.0, -0.03, 0.01, -0.01])
    b = np.array([0.02, 0.01, 0.0, 0.1, -0.01, -0.01, 0.0])
    np.testing.assert_array_equal(minmod(a, b), [0.02, 0.01, 0.0, 0.0, -0.01, 0.0, 0.0])


def test_ramp_oracle_plans_on_the_minmod_of_the_last_two_reference_changes() -> None:
    """reference_model="ramp" on the vector env (randomised plants, an autoreset inside):
    each row's duty is the full simulation's argmin against r + k·d with d the minmod of
    that row's last two reference changes, 0 in an episode's first two periods."""
    config = OracleConfig(reference_model="ramp", horizon=3, opening_weight=0.01)
    env = gym.make_vec(
        "PneumoActuatorRandomized-v1", num_envs=2, max_episode_steps=20,
        reference={"type": "sine", "frequency_range_hz": (0.5, 1.0)},
    )  # fmt: skip
    cands = REF.sorted_candidates(config)
    oracle = OracleController(config).bind(env)
    obs, info = env.reset(seed=6)
    starts = np.ones(2, dtype=bool)
    history = [[], []]
    ramped = 0
    for _ in range(30):
        oracle.observe(env, info)
        action, _ = oracle.predict(obs, None, starts, True)
        for i in range(2):
            history[i] = [] if starts[i] else history[i]
            history[i].append(float(obs[i, 1]))
            r = history[i][-3:]
            d = 0.0
            if len(r) == 3:
                d = float(minmod_scalar(r[2] - r[1], r[1] - r[0]))
            ramped += int(d != 0.0)
            state = np.array([info["state"][name][i] for name in L.STATE_NAMES])
            p = env.params[i].to_array()
            costs = np.empty(len(cands))
            REF.lookahead_costs(state, p, r[-1] * p[L.PC_X_CYL_MAX], cands, 1, 3, 0.01, costs,
                                d * p[L.PC_X_CYL_MAX])  # fmt: skip
            assert action[i, 0] == np.float32(cands[int(np.argmin(costs))])
        obs, _, term, trunc, info = env.step(action)
        starts = term | trunc
    env.close()
    assert ramped > 20


def minmod_scalar(a: float, b: float) -> float:
    return float(np.sign(a) * min(abs(a), abs(b))) if a * b > 0.0 else 0.0


def test_ramp_oracle_tracks_a_sine_better_than_the_held_reference() -> None:
    """Behaviour: on a 1 Hz sine of 0.2 stroke amplitude (nominal plant, 10 s) the ramp
    planner over 2 periods has less than half the held-reference planner's mean error with no
    more openings (measured 0.68 % / 368 against 1.76 % / 417), and a bad model is named."""
    from pneumo_env.evaluation.runner import run_episode

    ref = {"type": "sine", "frequency_range_hz": (1.0, 1.0), "amplitude_range": (0.2, 0.2),
           "offset_range": (0.5, 0.5)}  # fmt: skip
    out = {}
    for model in ("hold", "ramp"):
        config = OracleConfig(reference_model=model, horizon=2, opening_weight=0.01,
                              fine_band=FINE)  # fmt: skip
        tr = run_episode(OracleController(config), "PneumoActuator-v1", seed=0, n_steps=500,
                         env_kwargs={"reference": ref})  # fmt: skip
        err = float(np.mean(np.abs(tr.reference - tr.position)))
        out[model] = err, int(tr.supply_openings.sum() + tr.exhaust_openings.sum())
    assert out["ramp"][0] < 0.5 * out["hold"][0]
    assert out["ramp"][1] <= out["hold"][1]
    with pytest.raises(ValueError, match="reference_model='quadratic'"):
        OracleConfig(reference_model="quadratic")
