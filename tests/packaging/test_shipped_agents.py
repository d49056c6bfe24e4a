"""The shipped agents: package data, addressed by name, frozen, reproducing their record."""

from __future__ import annotations

import copy
import json
import shutil
from pathlib import Path

import pytest
import yaml

pytest.importorskip("stable_baselines3")

from agents import catalog, shipping  # noqa: E402
from agents.policy import SB3Policy  # noqa: E402
from pneumo_env.demo import DEMO_AGENTS  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = catalog.shipped_names()


def test_the_demo_agents_are_shipped_as_package_data():
    assert Path(str(catalog.shipped_root())) == ROOT / "agents" / "shipped"
    assert set(DEMO_AGENTS) <= set(SHIPPED)


@pytest.mark.parametrize("name", SHIPPED)
def test_a_shipped_agent_reproduces_its_golden_record(name):
    """Replayed with the recorded actions applied: the agent's actions within 1e-5 (float32
    rounding on another CPU), the plant's positions within 1e-9 of stroke."""
    golden = json.loads((ROOT / "agents/shipped" / name / catalog.GOLDEN).read_text())
    assert golden["steps"] == shipping.GOLDEN_STEPS == len(golden["action"]) - 1
    assert len(set(golden["action"])) > 50  # a record of a policy that acts, not of zeros
    shipping.verify(name)


@pytest.mark.parametrize("name", SHIPPED)
def test_a_shipped_agent_is_its_run_with_the_config_frozen(name):
    """Same model bytes as the run it came from; the config is the run's, base frozen."""
    d = ROOT / "agents/shipped" / name
    manifest = json.loads((d / catalog.MANIFEST).read_text())
    assert manifest["name"] == name and manifest["version"] >= 1
    for f, digest in manifest["files"].items():
        assert catalog.sha256((d / f).read_bytes()) == digest, f
    frozen = yaml.safe_load((d / catalog.CONFIG).read_text())
    run = ROOT / manifest["source"]
    if run.is_dir():  # runs/ is in the checkout (not in the wheel)
        assert (run / catalog.MODEL).read_bytes() == (d / catalog.MODEL).read_bytes()
        assert frozen == shipping.freeze_config(yaml.safe_load((run / "config.yaml").read_text()))
    if frozen.get("residual"):
        from baselines import CONTROLLERS

        base = frozen["residual"]["base"]
        fields = set(CONTROLLERS[base].config.__dataclass_fields__)
        assert set(frozen["residual"]["base_config"]) == fields  # every field, frozen


def test_a_retune_of_the_base_controller_does_not_change_a_shipped_agent(tmp_path, monkeypatch):
    """The residual agent's base is built from its frozen config, not today's tuned file."""
    import baselines

    name = "v1_residual_fuzzy"
    before = SB3Policy(name)
    frozen = before.describe()["base_config"]
    retuned = tmp_path / "configs"
    shutil.copytree(Path(str(baselines.tuned_dir())), retuned)
    data = yaml.safe_load((retuned / "fuzzy_i.yaml").read_text())
    data["u_zero"] = 2.0 * data["u_zero"]
    (retuned / "fuzzy_i.yaml").write_text(yaml.safe_dump(data))
    monkeypatch.setattr(baselines, "tuned_dir", lambda: retuned)
    assert baselines.make_config("fuzzy_i").u_zero == data["u_zero"]  # the retune took
    after = SB3Policy(name)
    assert after.describe()["base_config"] == frozen
    shipping.verify(name)


def test_an_agent_is_named_or_a_path():
    assert catalog.is_name("ppo_randomized") and catalog.is_name("a.b-c_1")
    for path in ("runs/ppo_randomized", "./ppo_randomized", "x/model.zip", "model.zip", "..", ""):
        assert not catalog.is_name(path), path
    assert not catalog.is_name(Path("ppo_randomized"))  # a Path is always a path
    with pytest.raises(ValueError, match=r"no shipped agent named 'nope'.*shipped: \["):
        SB3Policy("nope")


def test_the_golden_replay_names_the_first_period_an_action_or_position_leaves():
    """Tolerances that can fail: a recorded action moved by 1e-4 (ten times ACTION_ATOL) or a
    position by 1e-7 of stroke is refused at that period; the record itself passes."""
    policy = SB3Policy("v1_sac_scratch")
    golden = json.loads((ROOT / "agents/shipped/v1_sac_scratch" / catalog.GOLDEN).read_text())
    shipping.compare_golden(policy, golden)
    for key, k, delta in (("action", 137, 1e-4), ("position", 250, 1e-7)):
        bad = copy.deepcopy(golden)
        bad[key][k] += delta
        with pytest.raises(AssertionError, match=rf"{key} differs .* first at period {k} "):
            shipping.compare_golden(policy, bad)
    bad = copy.deepcopy(golden)
    bad["action"][50] = float("nan")
    with pytest.raises(AssertionError, match=r"first non-finite at period 50\)"):
        shipping.compare_golden(policy, bad)


def test_a_run_folder_loads_like_the_shipped_copy_of_it():
    name = "v1_sac_scratch"
    run = ROOT / "runs" / name
    if not run.is_dir():
        pytest.skip("no runs/ folder")
    a, b = SB3Policy(name), SB3Policy(run)
    assert a.name == b.name == "SAC (v1_sac_scratch)"
    assert a.env_kwargs == b.env_kwargs
    golden = json.loads((ROOT / "agents/shipped" / name / catalog.GOLDEN).read_text())
    shipping.compare_golden(b, golden)


def test_a_corrupt_shipped_file_is_refused_naming_it(tmp_path, monkeypatch):
    shutil.copytree(ROOT / "agents/shipped/v1_sac_scratch", tmp_path / "v1_sac_scratch")
    model = tmp_path / "v1_sac_scratch" / catalog.MODEL
    data = bytearray(model.read_bytes())
    data[len(data) // 2] ^= 0xFF
    model.write_bytes(bytes(data))
    monkeypatch.setattr(catalog, "shipped_root", lambda: tmp_path)
    with pytest.raises(ValueError, match=r"v1_sac_scratch/model\.zip: SHA-256 differs"):
        SB3Policy("v1_sac_scratch")
    model.unlink()
    with pytest.raises(FileNotFoundError, match=r"v1_sac_scratch/model\.zip"):
        SB3Policy("v1_sac_scratch")


def test_ship_is_one_command_and_keeps_the_version_of_an_unchanged_agent(tmp_path):
    run = ROOT / "runs" / "v1_sac_scratch"
    if not run.is_dir():
        pytest.skip("no runs/ folder")
    dest = tmp_path / "shipped"
    (dest / "stale_agent").mkdir(parents=True)
    shipped = ROOT / "agents/shipped/v1_sac_scratch"
    shutil.copytree(shipped, dest / "v1_sac_scratch")  # the set as committed
    scores = {"v1_sac_scratch": json.loads((shipped / shipping.SCORES).read_text())}
    fresh = shipping.ship(run, tmp_path / "fresh", scores=scores)  # no record to keep
    shipping.compare_golden(  # a new recording (on this CPU) replays the committed one
        SB3Policy(shipped), json.loads((fresh / catalog.GOLDEN).read_text())
    )
    shipping.ship_set([run], dest, root=ROOT, scores=scores)  # the committed record kept
    assert sorted(p.name for p in dest.iterdir()) == ["v1_sac_scratch"]  # exactly the set
    for f in ("model.zip", "config.yaml", "golden.json", shipping.SCORES):
        got = (dest / "v1_sac_scratch" / f).read_bytes()
        assert got == (ROOT / "agents/shipped/v1_sac_scratch" / f).read_bytes(), f
    manifests = [
        json.loads((d / "v1_sac_scratch" / catalog.MANIFEST).read_text())
        for d in (dest, ROOT / "agents/shipped")
    ]
    for m in manifests:
        m.pop("command")
    assert manifests[0] == manifests[1]
    shipping.ship_set([run], dest, root=ROOT, scores=scores)  # again: unchanged, same version
    assert json.loads((dest / "v1_sac_scratch" / catalog.MANIFEST).read_text())["version"] == 1
    other = tmp_path / "v1_sac_scratch"  # a retrained agent of that name: the version moves
    shutil.copytree(run, other)
    shutil.copyfile(ROOT / "runs/v1_ppo_scratch/model.zip", other / "model.zip")
    cfg = yaml.safe_load((other / "config.yaml").read_text())
    (other / "config.yaml").write_text(yaml.safe_dump({**cfg, "algo": "ppo"}))
    shipping.ship(other, dest)
    assert json.loads((dest / "v1_sac_scratch" / catalog.MANIFEST).read_text())["version"] == 2


@pytest.mark.parametrize("name", SHIPPED)
def test_a_shipped_agent_carries_its_test_split_scores(name):
    """suite_scores.json: TEST seeds only, every family and plant set, and (in the checkout)
    equal to the committed scoreboard's rows of the agent."""
    import csv

    import numpy as np

    from pneumo_env.benchmark import family_names, in_split

    scores = json.loads((ROOT / "agents/shipped" / name / shipping.SCORES).read_text())
    assert scores["split"] == "TEST"
    assert set(scores["per_family"]) == set(family_names())
    assert len(scores["per_plant_set"]) == 8
    assert all(in_split(f, s, "test") for f in family_names() for s in scores["seeds"])
    rows_csv = ROOT / "docs" / "scoreboard" / "rows.csv"
    if rows_csv.is_file():
        with open(rows_csv, newline="") as fh:
            mine = [r for r in csv.DictReader(fh) if r["policy"] == scores["evaluated_as"]]
        assert len(mine) == scores["overall"]["episodes"] == 640
        err = np.mean([float(r["mean_abs_error_pct"]) for r in mine])
        assert scores["overall"]["mean_abs_error_pct"] == pytest.approx(err, abs=1e-4)


def test_suite_scores_of_an_absent_policy_is_none():
    row = {"policy": "pid", "reference": "sine", "plant_set": "nominal", "seed": "1000",
           "mean_abs_error_pct": "1.0", "openings_per_min": "10"}  # fmt: skip
    assert shipping.suite_scores([row], "agent:nobody", {}) is None
    got = shipping.suite_scores([row, {**row, "seed": "1001", "openings_per_min": "20"}], "pid", {})
    assert got["overall"] == {"mean_abs_error_pct": 1.0, "openings_per_min": 15.0, "episodes": 2}
