"""scripts/rebuild_scoreboard.py (rebuild and merge a suite folder from its rows),
scripts/dead_band.py (static samples of a reference), scripts/pulse_stats.py (pulses) and
scripts/tracking_bias.py (lead and lag by the reference's motion)."""

from __future__ import annotations

import csv
import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest

from pneumo_env.evaluation.cli import main as evaluate

SCRIPTS = Path(__file__).resolve().parents[2] / "scripts"
SMALL = ["--reference", "sine", "--plants", "nominal", "default", "--seeds", "1000", "1001",
         "--steps", "150", "--workers", "1", "--no-progress"]  # fmt: skip


def _script(name: str):
    spec = importlib.util.spec_from_file_location(name, SCRIPTS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _untimed(path: Path) -> list[dict]:
    """The file's rows without the CPU-time columns (the only ones a rerun changes)."""
    with open(path, newline="") as fh:
        return [{k: v for k, v in r.items() if "cpu_s" not in k} for r in csv.DictReader(fh)]


def test_rebuild_keeps_rows_and_merge_equals_one_run(tmp_path) -> None:
    a, b, both = tmp_path / "a", tmp_path / "b", tmp_path / "both"
    assert evaluate(["--policies", "pid", *SMALL, "--out", str(a)]) == 0
    assert evaluate(["--policies", "fuzzy_i", *SMALL, "--out", str(b)]) == 0
    assert evaluate(["--policies", "pid", "fuzzy_i", *SMALL, "--out", str(both)]) == 0
    rebuild = _script("rebuild_scoreboard")
    rows_before = (a / "rows.csv").read_bytes()
    rebuild.main([str(a)])
    assert (a / "rows.csv").read_bytes() == rows_before  # numbers survive the round trip
    rebuild.main([str(a), "--add", str(b)])
    for name in ("rows.csv", "summary.csv"):  # (no agents: no paired.csv)
        assert _untimed(a / name) == _untimed(both / name), name
    run = json.loads((a / "run.json").read_text())
    assert [x["command"] for x in run["added_runs"]] == [
        json.loads((b / "run.json").read_text())["command"]
    ]
    with pytest.raises(SystemExit, match="already in"):
        rebuild.main([str(a), "--add", str(b)])


def test_merge_refuses_other_episodes(tmp_path) -> None:
    a, c = tmp_path / "a", tmp_path / "c"
    assert evaluate(["--policies", "pid", *SMALL, "--out", str(a)]) == 0
    other = [x if x != "1001" else "1002" for x in SMALL]
    assert evaluate(["--policies", "fuzzy_i", *other, "--out", str(c)]) == 0
    with pytest.raises(SystemExit, match="other episodes"):
        _script("rebuild_scoreboard").main([str(a), "--add", str(c)])


def _with_seeds(seeds: list[str]) -> list[str]:
    i = SMALL.index("--seeds")
    return [*SMALL[: i + 1], *seeds, *SMALL[i + 3 :]]


def test_more_seeds_merge_equals_one_run_with_all_seeds(tmp_path) -> None:
    """``--add-seeds``: the rows of a run on other seeds join the folder's; rows, summary and
    paired comparisons equal one run over all the seeds (a row depends only on its episode);
    a policy only the other folder ran is ignored; a seed run twice, other cells or a policy
    missing there are refused."""
    a, b, both = tmp_path / "a", tmp_path / "b", tmp_path / "both"
    agent = "agent:v1_residual_pid"  # an agent: the folder has paired comparisons
    assert evaluate(["--policies", "pid", agent, *_with_seeds(["1000", "1001"]),
                     "--out", str(a)]) == 0  # fmt: skip
    assert evaluate(["--policies", "pid", "fuzzy_i", agent, *_with_seeds(["1002", "1003"]),
                     "--out", str(b)]) == 0  # fmt: skip
    seeds = ["1000", "1001", "1002", "1003"]
    assert evaluate(["--policies", "pid", agent, *_with_seeds(seeds), "--out", str(both)]) == 0
    rebuild = _script("rebuild_scoreboard")
    rebuild.main([str(a), "--add-seeds", str(b)])
    for name in ("rows.csv", "summary.csv", "paired.csv"):
        assert _untimed(a / name) == _untimed(both / name), name
    assert {r["seed"] for r in _untimed(a / "rows.csv")} == set(seeds)
    assert "fuzzy_i" not in {r["policy"] for r in _untimed(a / "rows.csv")}
    run = json.loads((a / "run.json").read_text())
    assert [x["command"] for x in run["added_seeds"]] == [
        json.loads((b / "run.json").read_text())["command"]
    ]
    with pytest.raises(SystemExit, match=r"seeds \[1002, 1003\] in both"):
        rebuild.main([str(a), "--add-seeds", str(b)])
    c = tmp_path / "c"
    other_cells = [x if x != "default" else "harsh" for x in _with_seeds(["1004"])]
    assert evaluate(["--policies", "pid", agent, *other_cells, "--out", str(c)]) == 0
    with pytest.raises(SystemExit, match="other cells"):
        rebuild.main([str(a), "--add-seeds", str(c)])
    d = tmp_path / "d"
    assert evaluate(["--policies", "pid", *_with_seeds(["1005"]), "--out", str(d)]) == 0
    with pytest.raises(SystemExit, match="no rows there for"):
        rebuild.main([str(a), "--add-seeds", str(d)])


def test_static_mask_counts_samples_since_the_last_change() -> None:
    r = np.array([0.2, 0.2, 0.2, 0.5, 0.5, 0.5, 0.5, 0.1])
    mask = _script("dead_band").static_mask(r, 2)
    assert mask.tolist() == [False, False, True, False, False, True, True, False]


def test_goal_check_names_an_agent_missing_from_the_rows(monkeypatch, capsys) -> None:
    """An agent spelled otherwise than in rows.csv (a shipped name where the scoreboard has its
    run folder) is an error naming it and the agents there, not an empty table."""
    board = Path(__file__).resolve().parents[2] / "docs" / "scoreboard"
    goal_check = _script("goal_check")
    monkeypatch.setattr("sys.argv", ["goal_check.py", str(board), "--agent", "agent:nope"])
    with pytest.raises(SystemExit) as exc:
        goal_check.main()
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "'agent:nope' is not in" in err and "agent:v1_dagger_ppo" in err
    monkeypatch.setattr("sys.argv", ["goal_check.py", str(board), "--agent", "agent:v1_dagger_ppo"])
    goal_check.main()
    table = capsys.readouterr().out
    assert "| pid | 64 |" in table and "| resistance_feedforward | 64 |" in table


def test_goal_check_pairs_a_policy_from_the_rows_as_the_suite_does(
    tmp_path, monkeypatch, capsys
) -> None:
    """A policy without rows in paired.csv (here an agent whose paired rows are removed, and
    whose rows come from a second folder through ``--add``) is paired with the controllers
    from the rows: the table equals the one from the suite's own paired.csv, with the other
    paired rows or with no paired.csv at all."""
    import shutil

    board = Path(__file__).resolve().parents[2] / "docs" / "scoreboard"
    goal_check = _script("goal_check")
    agent = "agent:v1_dagger_ppo"
    monkeypatch.setattr("sys.argv", ["goal_check.py", str(board), "--agent", agent])
    goal_check.main()
    want = capsys.readouterr().out
    main, extra = tmp_path / "main", tmp_path / "extra"
    main.mkdir()
    extra.mkdir()
    with open(board / "rows.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    with open(board / "paired.csv", newline="") as fh:
        paired = list(csv.DictReader(fh))
    for path, keep in (
        (main / "rows.csv", [r for r in rows if r["policy"] != agent]),
        (extra / "rows.csv", [r for r in rows if r["policy"] == agent]),
        (main / "paired.csv", [r for r in paired if r["candidate"] != agent]),
    ):
        with open(path, "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=list(keep[0]))
            w.writeheader()
            w.writerows(keep)  # fmt: skip
    shutil.copy(board / "run.json", main / "run.json")
    argv = ["goal_check.py", str(main), "--add", str(extra), "--agent", agent]
    monkeypatch.setattr("sys.argv", argv)
    goal_check.main()
    got = capsys.readouterr().out
    assert got == want and "| pid | 64 |" in got
    (main / "paired.csv").unlink()  # a suite run of controllers and oracles writes none
    goal_check.main()
    assert capsys.readouterr().out == want


def test_goal_check_counts_a_cell_only_when_every_controller_is_beaten() -> None:
    """The goal's count: a cell is met only if the agent is better on both than each of the
    controllers there; one controller not beaten, or one missing, fails the cell."""
    goal_check = _script("goal_check")

    def row(family, plant_set, baseline, both):
        return {"candidate": "agent:a", "baseline": baseline, "reference": family,
                "plant_set": plant_set, "better_on_both": str(both)}  # fmt: skip

    paired = [row("sine", "nominal", c, True) for c in ("pid", "fuzzy_i")]
    paired += [row("sine", "harsh", "pid", True), row("sine", "harsh", "fuzzy_i", False)]
    paired += [row("chirp", "nominal", "pid", True)]  # fuzzy_i not paired there
    paired += [row("chirp", "harsh", c, True) for c in ("pid", "fuzzy_i")]
    paired += [{**row("chirp", "harsh", "pid", False), "candidate": "agent:b"}]
    got = goal_check.goal_cells(paired, "agent:a", ["pid", "fuzzy_i"])
    assert got == {
        "sine": {"nominal": True, "harsh": False},
        "chirp": {"nominal": False, "harsh": True},
    }
    assert goal_check.goal_cells(paired, "agent:a", ["pid"])["sine"]["harsh"] is True


def test_goal_check_counts_cells_better_in_the_mean_apart_from_significance() -> None:
    """significant=False counts a cell when every paired mean difference is below zero on both
    metrics, whether or not its interval excludes zero; a zero or positive one fails it."""
    goal_check = _script("goal_check")

    def row(plant_set, baseline, d_err, d_open, both=False):
        return {"candidate": "agent:a", "baseline": baseline, "reference": "sine",
                "plant_set": plant_set, "better_on_both": str(both),
                "mean_abs_error_pct_diff": str(d_err),
                "openings_per_min_diff": str(d_open)}  # fmt: skip

    paired = [row("nominal", "pid", -0.1, -5.0), row("nominal", "fuzzy_i", -0.01, -1.0)]
    paired += [row("harsh", "pid", -0.1, -5.0, True), row("harsh", "fuzzy_i", -0.1, 0.0)]
    got = goal_check.goal_cells(paired, "agent:a", ["pid", "fuzzy_i"], significant=False)
    assert got == {"sine": {"nominal": True, "harsh": False}}
    assert goal_check.goal_cells(paired, "agent:a", ["pid", "fuzzy_i"]) == {
        "sine": {"nominal": False, "harsh": False}
    }


def test_goal_families_pools_a_family_over_its_plant_sets() -> None:
    """goal_families pairs the agent with each controller over all of a family's episodes
    (plant set, seed): in `sine` the agent is 0.1 below PID's error and 5 below its openings
    on every episode of two plant sets (significant on 6 pairs; the cells split alone would
    hold 3 pairs each); in `chirp` one metric's mean difference is +0.5 openings over the
    family though one plant set's is -1, so the family fails; a controller without the
    family's episodes fails it too."""
    goal_check = _script("goal_check")
    rng = np.random.default_rng(3)

    def row(policy, family, plant_set, seed, err, opn):
        return {"policy": policy, "reference": family, "plant_set": plant_set, "seed": seed,
                "mean_abs_error_pct": err, "openings_per_min": opn}  # fmt: skip

    rows = []
    for family, d_open in (("sine", {"a": -5.0, "b": -5.0}), ("chirp", {"a": -1.0, "b": 2.0})):
        for plant_set in ("a", "b"):
            for seed in range(3):
                e, o = 1.0 + rng.random(), 600.0 + 50 * rng.random()
                rows += [row("pid", family, plant_set, seed, e, o)]
                rows += [row("agent:x", family, plant_set, seed, e - 0.1,
                             o + d_open[plant_set] + 0.01 * seed)]  # fmt: skip
    assert goal_check.goal_families(rows, "agent:x", ["pid"]) == {"sine": True, "chirp": False}
    assert goal_check.goal_families(rows, "agent:x", ["pid"], significant=False) == {
        "sine": True, "chirp": False
    }  # fmt: skip
    assert goal_check.goal_families(rows, "agent:x", ["pid", "fuzzy_i"]) == {
        "sine": False, "chirp": False
    }  # fmt: skip
    # a mean below zero whose interval is not: five pairs -5 openings, one +15 (mean -1.7)
    noisy = [dict(r) for r in rows if r["reference"] == "sine"]
    noisy[1]["openings_per_min"] += 20.0  # the agent's row of (a, 0)
    assert goal_check.goal_families(noisy, "agent:x", ["pid"]) == {"sine": False}
    assert goal_check.goal_families(noisy, "agent:x", ["pid"], significant=False) == {"sine": True}
    # no controller: nothing was beaten (not a vacuous "every controller")
    assert goal_check.goal_families(rows, "agent:x", []) == {"sine": False, "chirp": False}


def test_goal_check_refuses_rows_without_a_controller(tmp_path, monkeypatch, capsys) -> None:
    """A folder of agent rows only is an error naming the cure (--add the controllers'
    folder), not a table of vacuous wins."""
    goal_check = _script("goal_check")
    folder = tmp_path / "only_agent"
    folder.mkdir()
    with open(folder / "rows.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["policy", "reference", "plant_set", "seed", "mean_abs_error_pct",
                    "openings_per_min"])  # fmt: skip
        w.writerow(["agent:x", "sine", "nominal", 1000, 0.5, 300.0])
    monkeypatch.setattr("sys.argv", ["goal_check.py", str(folder), "--agent", "agent:x"])
    with pytest.raises(SystemExit):
        goal_check.main()
    assert "no controller to compare with; --add" in capsys.readouterr().err


def test_pulse_stats_counts_pulses_flips_and_hold_openings() -> None:
    """scripts/pulse_stats.py on hand-made traces of one episode: a step of the reference at
    period 10 (periods 0-4 and 10-14 are not holds: fewer than 5 unchanged periods before
    them), pulses of +0.3, −0.3, +0.3 and sub-threshold duties of 0.1 (not pulses)."""
    from types import SimpleNamespace

    ps = _script("pulse_stats")
    n = 30
    ref = np.where(np.arange(n) < 10, 0.2, 0.5)[:, None]
    duty = np.zeros((n, 1))
    duty[[3, 12, 20], 0] = [0.3, -0.3, 0.3]
    duty[[6, 25], 0] = 0.1
    openings = np.zeros((n, 1, 2), dtype=np.int64)
    openings[[3, 20], 0, 0] = 1  # supply openings: period 3 (not a hold), period 20 (a hold)
    openings[12, 0, 1] = 1  # an exhaust opening during the move after the step
    st = ps.episode_stats(SimpleNamespace(reference=ref, duty=duty, openings=openings))
    assert st["pulses"][0] == 3  # 0.1 is below PULSE_DUTY
    assert st["flips"][0] == 2  # + to −, − to +
    assert st["hold_periods"][0] == n - 10  # periods 5-9 and 15-29
    assert st["hold_openings"][0] == 1 and st["move_openings"][0] == 2


def test_pulse_stats_dead_zone_zeroes_small_actions() -> None:
    ps = _script("pulse_stats")

    class Fixed:
        env_kwargs = {"history": 2}

        def predict(self, obs, state=None, episode_start=None, deterministic=True):
            return np.array([[0.05], [-0.15], [0.25], [-0.9]], np.float32), None

    dz = ps.DeadZone(Fixed(), 0.2)
    action, _ = dz.predict(np.zeros((4, 3)))
    np.testing.assert_array_equal(action[:, 0], np.float32([0.0, 0.0, 0.25, -0.9]))
    assert dz.env_kwargs == {"history": 2}


def test_tracking_bias_signs_a_lead_and_a_lag_by_the_reference_motion() -> None:
    motion_split = _script("tracking_bias").motion_split
    # A ramp up then down (0.01 per period) with a hold between: the piston is 0.002 ahead
    # while rising, 0.003 behind (above the reference) while falling, 0.001 above when holding.
    up = np.linspace(0.0, 0.1, 11)
    r = np.concatenate([up, [0.1] * 5, up[::-1][1:]])
    x = r.copy()
    x[1:11] += 0.002
    x[11:16] += 0.001
    x[16:] += 0.003
    split = motion_split(r, x)
    assert split["rise"][0] == pytest.approx(10 / r.size)
    assert split["rise"][1:] == pytest.approx((0.2, 0.2))
    assert split["fall"][1:] == pytest.approx((0.3, -0.3))  # behind the falling reference
    # the hold: sample 0 (no change, no error) and the five held samples, each 0.001 up
    hold_share, hold_abs, hold_signed = split["hold"]
    assert hold_share == pytest.approx(6 / r.size)
    assert hold_abs == pytest.approx(hold_signed) == pytest.approx(0.1 * 5 / 6)
    assert sum(v[0] for v in split.values()) == pytest.approx(1.0)
    with pytest.raises(ValueError, match="shape"):
        motion_split(r, x[:-1])


def test_tracking_bias_cli_prints_a_line_per_policy_and_plant_set(capsys) -> None:
    tracking_bias = _script("tracking_bias")
    argv = ["--policies", "pid", "fuzzy_i", "--reference", "sine", "--plants", "nominal",
            "default", "--seeds", "9000", "--steps", "200"]  # fmt: skip
    assert tracking_bias.main(argv) == 0
    lines = [ln for ln in capsys.readouterr().out.splitlines() if ln.startswith("| pid |")
             or ln.startswith("| fuzzy_i |")]  # fmt: skip
    assert len(lines) == 4
    for ln in lines:
        shares = [float(c.split(",")[0]) for c in ln.strip("|").split("|")[3:]]
        assert sum(shares) == pytest.approx(1.0, abs=0.011)  # printed to 2 decimals
    with pytest.raises(SystemExit):
        tracking_bias.main(["--policies", "pid", "--steps", "1"])


def test_seeds_to_resolve_is_the_first_seed_count_whose_interval_excludes_zero() -> None:
    """At the measured mean d and spread s (from the 95 % half-width over n seeds), the count
    m returned is the first with t_{m-1}·s/√m < |d|: it holds at m and fails at m − 1; an
    interval already excluding zero needs n; a zero difference never resolves (the cap)."""
    from scipy import stats

    goal_check = _script("goal_check")
    n, d, hw = 10, -1.0, 1.5
    s = hw * np.sqrt(n) / stats.t.ppf(0.975, n - 1)
    m = goal_check.seeds_to_resolve(d, hw, n)
    assert 15 <= m <= 25  # ≈ (2 s / |d|)² = 17.6 plus the t factor's excess
    assert stats.t.ppf(0.975, m - 1) * s / np.sqrt(m) < abs(d)
    assert stats.t.ppf(0.975, m - 2) * s / np.sqrt(m - 1) >= abs(d)
    assert goal_check.seeds_to_resolve(-1.0, 0.5, n) == n
    assert goal_check.seeds_to_resolve(0.0, 0.5, n) == 10_000
    assert goal_check.seeds_to_resolve(1.0, 3.0, n) == goal_check.seeds_to_resolve(-1.0, 3.0, n)


def test_resolve_counts_takes_the_weakest_comparison_of_the_cells_better_in_the_mean() -> None:
    goal_check = _script("goal_check")

    def row(plant_set, baseline, d_err, ci_err, d_open, ci_open):
        return {"candidate": "agent:a", "baseline": baseline, "reference": "sine",
                "plant_set": plant_set, "better_on_both": str(ci_err < -d_err and
                                                               ci_open < -d_open),
                "mean_abs_error_pct_diff": str(d_err), "mean_abs_error_pct_diff_ci": str(ci_err),
                "openings_per_min_diff": str(d_open), "openings_per_min_diff_ci": str(ci_open),
                "seeds": "10"}  # fmt: skip

    paired = [
        row("nominal", "pid", -0.1, 0.05, -5.0, 1.0),  # significant on both: 10 seeds
        row("nominal", "fuzzy_i", -0.1, 0.15, -5.0, 1.0),  # its error needs more
        row("harsh", "pid", -0.1, 0.05, 1.0, 1.0),  # worse on openings: not counted
    ]
    need = goal_check.resolve_counts(paired, "agent:a", ["pid", "fuzzy_i"])
    assert set(need) == {("sine", "nominal")}
    assert need[("sine", "nominal")] == goal_check.seeds_to_resolve(-0.1, 0.15, 10) > 10


def test_cell_grid_names_each_controller_and_metric_a_cell_misses() -> None:
    """A cell is "ok" only when every comparison is significantly better; else each
    controller letter with e/o, upper-case when significantly worse, lower-case unresolved."""
    goal_check = _script("goal_check")

    def row(plant_set, baseline, d_err, ci_err, d_open, ci_open):
        return {"candidate": "agent:a", "baseline": baseline, "reference": "sine",
                "plant_set": plant_set, "mean_abs_error_pct_diff": str(d_err),
                "mean_abs_error_pct_diff_ci": str(ci_err), "openings_per_min_diff": str(d_open),
                "openings_per_min_diff_ci": str(ci_open)}  # fmt: skip

    paired = [
        row("nominal", "pid", -0.1, 0.05, -5.0, 1.0),
        row("nominal", "resistance_feedforward", -0.1, 0.05, -5.0, 1.0),
        row("harsh", "pid", -0.1, 0.2, 3.0, 1.0),  # error unresolved, openings worse
        row("harsh", "resistance_feedforward", 0.2, 0.1, -5.0, 6.0),  # worse; unresolved
    ]
    grid = goal_check.cell_grid(paired, "agent:a", ["pid", "resistance_feedforward"])
    assert grid == {"sine": {"nominal": "ok", "harsh": "pe Po Re ro"}}


def test_evaluate_records_the_revision_it_started_on(tmp_path, monkeypatch) -> None:
    """A long run can outlive a commit: run.json names the tree the episodes ran on (the
    revision read before the first job), not the one at the end."""
    import pneumo_env.evaluation.cli as cli
    import pneumo_env.evaluation.suite as suite

    ran = []
    run_jobs = suite.run_jobs

    def jobs_then_commit(*args, **kwargs):
        rows = run_jobs(*args, **kwargs)
        ran.append(True)  # a commit lands while the episodes run
        return rows

    monkeypatch.setattr(suite, "run_jobs", jobs_then_commit)
    monkeypatch.setattr(cli, "git_revision", lambda: "after" if ran else "before")
    out = tmp_path / "a"
    assert evaluate(["--policies", "pid", *SMALL, "--out", str(out)]) == 0
    assert ran and json.loads((out / "run.json").read_text())["git_revision"] == "before"


def _gap_rows(path: Path, rows: list[tuple[str, str, int, float, float]]) -> None:
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["policy", "reference", "plant_set", "seed", "mean_abs_error_pct",
                    "openings_per_min"])  # fmt: skip
        for pol, ps, seed, e, o in rows:
            w.writerow([pol, "driving_smooth", ps, seed, e, o])
        w.writerow(["agent", "sine", "nominal", 1, 9.0, 9.0])  # another family: ignored


def test_oracle_gap_shares_and_their_bootstrap_interval(tmp_path, capsys) -> None:
    """Base 1.0 / 400, oracle 0.5 / 200 in every cell; the agent 0.75 / 300 on nominal and
    0.55 / 220 and 0.95 / 380 on the two default seeds: its shares are exactly
    (1 − mean) / 0.5 = 50 % (error (0.75 + 0.55 + 0.95) / 3 = 0.75; openings 300). The
    resamples keep each plant set's seed count, so the nominal cell is always in and a
    resample's share is one of three values: both default draws 0.55 (error 0.617: 76.7 %),
    one of each (50 %), both 0.95 (0.883: 23.3 %), with probabilities 1/4, 1/2, 1/4 (±3 %
    of 4000 draws); the interval brackets the estimate. The same seed gives the same
    resamples; a policy missing a cell is left out."""
    oracle_gap = _script("oracle_gap")
    rows = []
    for ps, seed in (("nominal", 1), ("default", 1), ("default", 2)):
        rows += [("fuzzy_i", ps, seed, 1.0, 400.0), ("oracle", ps, seed, 0.5, 200.0)]
    rows += [("agent", "nominal", 1, 0.75, 300.0), ("agent", "default", 1, 0.55, 220.0),
             ("agent", "default", 2, 0.95, 380.0),
             ("partial", "nominal", 1, 0.6, 250.0)]  # fmt: skip
    path = tmp_path / "rows.csv"
    _gap_rows(path, rows)
    by = oracle_gap.read_cells([str(path)], "driving_smooth")
    cells = sorted({(ps, s) for (pol, ps, s) in by if pol == "oracle"})
    arrays = oracle_gap.policy_arrays(by, cells)
    assert set(arrays) == {"fuzzy_i", "oracle", "agent"}
    shares = oracle_gap.gap_shares(arrays["agent"], arrays["fuzzy_i"], arrays["oracle"])
    np.testing.assert_allclose(shares, [50.0, 50.0], atol=1e-9)
    groups = [ps for ps, _ in cells]
    bs = oracle_gap.bootstrap_shares(arrays["agent"], arrays["fuzzy_i"], arrays["oracle"],
                                     groups, 4000, 3)  # fmt: skip
    lo, hi = np.percentile(bs, [2.5, 97.5], axis=0)
    assert np.all(lo < shares) and np.all(shares < hi)
    values, counts = np.unique(np.round(bs[:, 0], 6), return_counts=True)
    np.testing.assert_allclose(values, [23.3333, 50.0, 76.6667], atol=1e-3)
    np.testing.assert_allclose(counts / 4000, [0.25, 0.5, 0.25], atol=0.03)
    np.testing.assert_allclose(bs[:, 0], bs[:, 1], atol=1e-9)  # both metrics move together here
    again = oracle_gap.bootstrap_shares(arrays["agent"], arrays["fuzzy_i"], arrays["oracle"],
                                        groups, 4000, 3)  # fmt: skip
    np.testing.assert_array_equal(bs, again)
    oracle_gap.main([str(path), "--bootstrap", "500", "--seed", "1"])
    out = capsys.readouterr().out
    assert "| agent | 0.750 | 300 | 50 % | 50 % |" in out and "partial" not in out


def _select_script(monkeypatch):
    monkeypatch.syspath_prepend(str(SCRIPTS))  # it imports goal_check, as when run from scripts/
    return _script("select_checkpoint")


def _rows_for_selection() -> list[dict]:
    """Two families x two plant sets x 3 seeds; PID and fuzzy-I (0.05 more error, one opening
    fewer), and three candidates. ``a``: 0.1 less error and 10 fewer openings than PID in
    three cells, 0.3 more error in sine/harsh (cells 3; the sine family lost, families 1).
    ``c``: the same pattern at -0.05 / +0.1 (cells 3, families 1, 0.0125 less mean error than
    ``a``). ``b``: 0.5 less error everywhere, 10 fewer openings on nominal and 30 more on harsh
    (cells 2, families 0, the least error)."""
    rng = np.random.default_rng(5)
    lose = ("sine", "harsh")
    rows = []
    for family in ("sine", "chirp"):
        for plant_set in ("nominal", "harsh"):
            for seed in range(3):
                e, o = 1.0 + rng.random(), 600.0 + 50 * rng.random()
                cell = (family, plant_set)
                for policy, err, opn in (
                    ("pid", e, o),
                    ("fuzzy_i", e + 0.05, o - 1.0),
                    ("agent:a", e + (0.3 if cell == lose else -0.1), o - 10.0),
                    ("agent:b", e - 0.5, o + (-10.0 if plant_set == "nominal" else 30.0)),
                    ("agent:c", e + (0.1 if cell == lose else -0.05), o - 10.0),
                ):
                    rows.append({"reference": family, "plant_set": plant_set, "seed": seed,
                                 "policy": policy, "mean_abs_error_pct": err,
                                 "openings_per_min": opn})  # fmt: skip
    return rows


def _write_rows(folder: Path, rows: list[dict]) -> None:
    folder.mkdir()
    with open(folder / "rows.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def test_select_checkpoint_ranks_cells_then_families_then_error(monkeypatch) -> None:
    """The candidate with the most cells better on both than every controller in the mean is
    chosen over one with less error; a tie in cells goes to the one with more families, and a
    tie in both to the lower suite-mean error."""
    sel = _select_script(monkeypatch)
    rows = _rows_for_selection()
    scores = sel.score(rows, ["agent:a", "agent:b", "agent:c"], ["pid", "fuzzy_i"])
    got = {s["policy"]: (s["cells"], s["families"]) for s in scores}
    assert got == {"agent:a": (3, 1), "agent:b": (2, 0), "agent:c": (3, 1)}
    assert all(s["n_cells"] == 4 and s["episodes"] == 12 for s in scores)
    err = {s["policy"]: s["error"] for s in scores}
    assert err["agent:b"] < err["agent:c"] < err["agent:a"]
    assert err["agent:a"] - err["agent:c"] == pytest.approx(0.0125, abs=1e-12)
    assert sel.choose(scores)["policy"] == "agent:c"  # a tie with a in cells and families
    assert sel.choose([s for s in scores if s["policy"] != "agent:c"])["policy"] == "agent:a"
    more_fams = [dict(s, families=2) if s["policy"] == "agent:a" else s for s in scores]
    assert sel.choose(more_fams)["policy"] == "agent:a"


def test_select_checkpoint_cli_writes_its_choice_and_refuses_rows_without_controllers(
    tmp_path, monkeypatch, capsys
) -> None:
    sel = _select_script(monkeypatch)
    rows = _rows_for_selection()
    cands, ctrls = tmp_path / "cands", tmp_path / "ctrls"
    for folder, learned in ((cands, True), (ctrls, False)):
        _write_rows(folder, [r for r in rows if r["policy"].startswith("agent:") == learned])
    out = tmp_path / "selection.json"
    monkeypatch.setattr("sys.argv", ["select_checkpoint.py", str(cands), "--add", str(ctrls),
                                     "--json", str(out)])  # fmt: skip
    sel.main()
    printed = capsys.readouterr().out
    assert "| agent:c **chosen** | 3 / 4 | 1 |" in printed
    got = json.loads(out.read_text())
    assert got["chosen"] == "agent:c" and got["controllers"] == ["pid", "fuzzy_i"]
    assert got["seeds"] == [0, 1, 2] and len(got["scores"]) == 3
    monkeypatch.setattr("sys.argv", ["select_checkpoint.py", str(cands)])
    with pytest.raises(SystemExit):
        sel.main()
    assert "need candidates" in capsys.readouterr().err


def test_select_checkpoint_controllers_from_joins_only_that_folders_controllers(
    tmp_path, monkeypatch
) -> None:
    """``--controllers-from``: the folder's controller rows join, its agents do not become
    candidates (it holds agent:c, which would be chosen if it were one)."""
    sel = _select_script(monkeypatch)
    rows = _rows_for_selection()
    every = tmp_path / "every"
    _write_rows(every, rows)
    only_ab = tmp_path / "only_ab"
    _write_rows(only_ab, [r for r in rows if r["policy"] in ("agent:a", "agent:b")])
    out = tmp_path / "selection.json"
    argv = ["x", str(only_ab), "--controllers-from", str(every), "--json", str(out)]
    monkeypatch.setattr("sys.argv", argv)
    sel.main()
    got = json.loads(out.read_text())
    assert [s["policy"] for s in got["scores"]] == ["agent:a", "agent:b"]
    assert got["chosen"] == "agent:a" and got["controllers"] == ["pid", "fuzzy_i"]


def test_select_checkpoint_judge_scores_the_same_candidates_elsewhere_and_ranks_agreement(
    tmp_path, monkeypatch, capsys
) -> None:
    """``--judge`` rescores the candidates on another suite after the choice (which it does not
    change) and gives Spearman's rho of the two orders: +1 on a copy of the selection rows,
    -1 by error when the judge reverses the candidates' errors; an episode that differs
    between two judge folders is an error."""
    sel = _select_script(monkeypatch)
    rows = _rows_for_selection()
    _write_rows(tmp_path / "sel", rows)
    _write_rows(tmp_path / "same", rows)
    shift = {"agent:a": -1.0, "agent:b": +1.0, "agent:c": 0.0}  # error order a < c < b
    _write_rows(tmp_path / "flip", [dict(r, mean_abs_error_pct=r["mean_abs_error_pct"]
                                         + shift.get(r["policy"], 0.0)) for r in rows])  # fmt: skip
    out = tmp_path / "s.json"
    for judge, rho_error in (("same", 1.0), ("flip", -1.0)):
        argv = ["x", str(tmp_path / "sel"), "--judge", str(tmp_path / judge), "--json", str(out)]
        monkeypatch.setattr("sys.argv", argv)
        sel.main()
        got = json.loads(out.read_text())
        assert got["chosen"] == "agent:c"  # the judge does not change the choice
        assert got["rank_agreement"]["error"]["rho"] == pytest.approx(rho_error, abs=1e-12)
        assert got["judge_seeds"] == [0, 1, 2] and len(got["judged"]) == 3
    assert got["rank_agreement"]["cells"]["rho"] < 1.0  # the flipped judge loses a's cells
    # paired over the flipped judge's 12 episodes: c - a = +1 - 0.0125 (c: 0.05 more error
    # than a in 9 episodes, 0.2 less in 3), c - b = -1 + 0.4875; openings c - b: 0 on nominal,
    # -40 on harsh
    minus = got["chosen_minus"]
    assert minus["agent:a"]["error"][0] == pytest.approx(0.9875, abs=1e-9)
    assert minus["agent:a"]["openings"] == pytest.approx([0.0, 0.0], abs=1e-9)
    assert minus["agent:b"]["error"][0] == pytest.approx(-0.5125, abs=1e-9)
    assert minus["agent:b"]["openings"][0] == pytest.approx(-20.0, abs=1e-9)
    assert minus["mean of the candidates"]["error"][0] == pytest.approx(0.475 / 3, abs=1e-9)
    assert "Spearman rho by error: -1.00" in capsys.readouterr().out
    argv = ["x", str(tmp_path / "sel"), "--judge", str(tmp_path / "same"),
            "--judge", str(tmp_path / "flip")]  # fmt: skip
    monkeypatch.setattr("sys.argv", argv)
    with pytest.raises(SystemExit, match="differs between the folders"):
        sel.main()
