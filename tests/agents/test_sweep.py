"""A sweep of two trials gives the same runs locally and on a local 2-CPU Ray instance."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from agents.sweep import absolute_paths, parse_grid, run_sweep, trial_configs


def _base(out_dir) -> dict:
    return {
        "name": "tiny",
        "algo": "ppo",
        "env_id": "PneumoActuator-v1",
        "env_kwargs": {"max_episode_steps": 40},
        "n_envs": 1,
        "total_timesteps": 128,
        "seed": 0,
        "eval_env_id": "PneumoActuator-v1",
        "eval_env_kwargs": {"max_episode_steps": 40},
        "eval_seeds": [10_000],
        "eval_every": 128,
        "checkpoint_every": 0,
        "algo_kwargs": {"n_steps": 64, "batch_size": 32, "n_epochs": 1},
        "out_dir": str(out_dir),
        "progress_bar": False,
    }


def test_grid_and_trial_names() -> None:
    grid = parse_grid(["opening_weight=0.01,0.05", "algo_kwargs.gamma=0.99"])
    assert grid == {"opening_weight": [0.01, 0.05], "algo_kwargs.gamma": [0.99]}
    trials = trial_configs({"name": "x", "env_kwargs": {"history": 2}}, grid, [1, 2])
    assert trials[0]["eval_env_kwargs"] == {"opening_weight": 0.01}
    assert [t["name"] for t in trials] == [
        "x__opening_weight=0.01_gamma=0.99_s1", "x__opening_weight=0.01_gamma=0.99_s2",
        "x__opening_weight=0.05_gamma=0.99_s1", "x__opening_weight=0.05_gamma=0.99_s2",
    ]  # fmt: skip
    assert trials[2]["env_kwargs"] == {"history": 2, "opening_weight": 0.05}
    with pytest.raises(ValueError, match="key=v1,v2"):
        parse_grid(["opening_weight"])


def test_a_grid_key_reaches_into_one_env_group() -> None:
    """env_groups.<j>.env_kwargs.<option> sets that group's option only, copies (the base
    config is unchanged), names the run g<j>_<option>; a bad index or a path through a
    scalar is an error naming the key."""
    base = {"name": "x", "env_groups": [
        {"n_envs": 4, "env_kwargs": {"history": 2}},
        {"n_envs": 4, "env_kwargs": {"opening_weight": 2.0}},
    ]}  # fmt: skip
    trials = trial_configs(base, parse_grid(["env_groups.1.env_kwargs.opening_weight=3,4"]), [7])
    assert [t["name"] for t in trials] == ["x__g1_opening_weight=3_s7", "x__g1_opening_weight=4_s7"]
    assert trials[1]["env_groups"] == [
        {"n_envs": 4, "env_kwargs": {"history": 2}},
        {"n_envs": 4, "env_kwargs": {"opening_weight": 4}},
    ]
    assert base["env_groups"][1]["env_kwargs"] == {"opening_weight": 2.0}
    with pytest.raises(ValueError, match=r"env_groups\.2\.n_envs.*not an index of a list of 2"):
        trial_configs(base, parse_grid(["env_groups.2.n_envs=3"]), [7])
    with pytest.raises(ValueError, match=r"'name\.x'.*inside a str"):
        trial_configs(base, parse_grid(["name.x=3"]), [7])


@pytest.mark.slow
def test_trial_paths_are_made_absolute_for_ray(tmp_path, monkeypatch) -> None:
    """A Ray trial runs in a folder of its own: out_dir and init_from must not be relative."""
    monkeypatch.chdir(tmp_path)
    t = absolute_paths({"name": "x", "out_dir": "runs", "init_from": "runs/a/model.zip"})
    assert t["out_dir"] == str(tmp_path / "runs")
    assert t["init_from"] == str(tmp_path / "runs" / "a" / "model.zip")
    assert "init_from" not in absolute_paths({"name": "x"})


def test_ray_sweep_of_two_trials_equals_local(tmp_path, monkeypatch) -> None:
    ray = pytest.importorskip("ray", reason="the [scale] extra (Ray) is not installed")
    from stable_baselines3 import PPO

    grid = parse_grid(["opening_weight=0.01,0.05"])
    local = run_sweep(trial_configs(_base(tmp_path / "local"), grid, [3]))
    monkeypatch.chdir(tmp_path)  # a relative out_dir must land here, not in Ray's trial folder
    try:
        remote = run_sweep(trial_configs(_base("ray"), grid, [3]), ray=True)
    finally:
        ray.shutdown()
    assert all(Path(r["run_dir"]).parent == tmp_path / "ray" for r in remote)
    obs = np.random.default_rng(0).uniform(-0.2, 1.2, (64, 4)).astype(np.float32)
    for a, b in zip(local, remote, strict=True):
        assert a["name"] == b["name"] and a["return_mean"] == b["return_mean"]
        ma = PPO.load(f"{a['run_dir']}/model.zip", device="cpu")
        mb = PPO.load(f"{b['run_dir']}/model.zip", device="cpu")
        np.testing.assert_array_equal(ma.predict(obs, deterministic=True)[0],
                                      mb.predict(obs, deterministic=True)[0])  # fmt: skip
        curve_a = json.loads((tmp_path / "local" / a["name"] / "final_eval.json").read_text())
        assert curve_a["return_mean"] == a["return_mean"]
