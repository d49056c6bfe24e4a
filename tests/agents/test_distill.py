"""The distilled fixed-point lookup table (agents/distill.py)."""

import numpy as np
import pytest

from agents.distill import CHANGE_GRID, ERROR_GRID, POSITION_GRID, Q15, TablePolicy, fit_table
from pneumo_env.envs.observation import ObservationLayout
from pneumo_env.errors import UserError

OBS = {"history": 2, "include_coil_resistance": True}
SHAPE = (len(ERROR_GRID), len(POSITION_GRID), len(CHANGE_GRID))


def _linear(e, y, dy):
    return 0.8 * e - 0.1 * y + 2.0 * dy  # |f| <= 0.44 on the grid: never clipped


def _table_of(f) -> TablePolicy:
    e, y, d = np.meshgrid(ERROR_GRID, POSITION_GRID, CHANGE_GRID, indexing="ij")
    values = np.round(np.clip(f(e, y, d), -1, 1) * Q15).astype(np.int16)
    return TablePolicy(values=values, observation=dict(OBS))


def _obs(e, y, dy) -> np.ndarray:
    lay = ObservationLayout.from_env_kwargs(OBS)
    obs = np.zeros((len(e), lay.size), dtype=np.float32)
    obs[:, lay.error], obs[:, lay.position] = e, y
    obs[:, lay.reference] = y + e
    obs[:, lay.position_history.start] = y - dy
    return obs


def _inputs(n, rng):
    return (rng.uniform(-0.29, 0.29, n), rng.uniform(0, 1, n), rng.uniform(-0.049, 0.049, n))


def test_trilinear_interpolation_is_exact_for_a_linear_map():
    """Inside the grid, trilinear interpolation of a linear function is the function: the
    table reproduces it to its Q15 rounding (0.5/32767 per entry) plus the float32 inputs."""
    rng = np.random.default_rng(0)
    e, y, dy = _inputs(2000, rng)
    a = _table_of(_linear).act(_obs(e, y, dy))[:, 0]
    np.testing.assert_allclose(a, _linear(e, y, dy), atol=1e-4)


def test_inputs_outside_the_grid_are_clipped_to_its_edge():
    t = _table_of(lambda e, y, d: 0.5 * e + 0.1 * y)
    inside = t.act(_obs(np.array([0.3]), np.array([0.5]), np.array([0.0])))
    outside = t.act(_obs(np.array([3.0]), np.array([0.5]), np.array([0.0])))
    np.testing.assert_array_equal(inside, outside)


def test_fit_recovers_a_table_from_its_own_actions():
    """Least squares on data a table generated gives that table back (to 2 Q15 steps in the
    cells the data covers well) with a small ridge."""
    rng = np.random.default_rng(1)
    truth = _table_of(lambda e, y, d: np.tanh(20 * e) * (0.4 + 0.2 * y) + 3 * d)
    e, y, dy = _inputs(60_000, rng)
    obs = _obs(e, y, dy)
    blank = TablePolicy(values=np.zeros(SHAPE, np.int16), observation=dict(OBS))
    fitted = fit_table(blank, obs, truth.act(obs)[:, 0], ridge=1e-6)
    probe = _obs(*_inputs(3000, rng))
    np.testing.assert_allclose(fitted.act(probe), truth.act(probe), atol=2e-3)


def test_file_round_trip_and_bad_files(tmp_path):
    t = _table_of(_linear)
    path = t.save(tmp_path / "t.yaml")
    back = TablePolicy.load(path)
    np.testing.assert_array_equal(back.values, t.values)
    assert back.observation == OBS and back.errors == t.errors
    (tmp_path / "bad.yaml").write_text("format: something else\n")
    with pytest.raises(UserError, match="not a pneumo-env table policy"):
        TablePolicy.load(tmp_path / "bad.yaml")
    with pytest.raises(ValueError, match="int16 of shape"):
        TablePolicy(values=np.zeros((3, 3, 3), np.int16), observation=dict(OBS))
    with pytest.raises(ValueError, match="history"):
        TablePolicy(values=np.zeros(SHAPE, np.int16), observation={"history": 0})


@pytest.mark.slow
def test_distilling_a_shipped_agent_is_reproducible_and_runs_in_the_suite(tmp_path):
    """A short distillation of a shipped agent: the same seed gives the same table, the table
    tracks the teacher better than a zero table does, and the suite runs it by file name."""
    from agents.distill import distill
    from pneumo_env.evaluation.suite import run_jobs, suite_jobs
    from pneumo_env.policies import make_policy

    a, rows = distill("v1_ppo_scratch", iterations=2, steps=60, n_envs=2, progress=False)
    b, _ = distill("v1_ppo_scratch", iterations=2, steps=60, n_envs=2, progress=False)
    np.testing.assert_array_equal(a.values, b.values)
    last = rows[-1]
    assert last["samples"] == 2 * 2 * 60
    assert last["rms_to_teacher"] < 0.8 * last["teacher_rms"]  # a zero table: teacher_rms
    path = a.save(tmp_path / "table.yaml")
    policy = make_policy(f"table:{path}")
    assert policy.env_kwargs == {"history": 4, "include_coil_resistance": True}
    jobs = suite_jobs([f"table:{path}"], ["step_ladder"], ["nominal"], [9000], steps=100)
    (row,) = run_jobs(jobs)
    assert row["steps"] == 100 and np.isfinite(row["mean_abs_error_pct"])
