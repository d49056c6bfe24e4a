"""scripts/rebuild_scoreboard.py (rebuild and merge a suite folder from its rows) and
scripts/dead_band.py (static samples of a reference)."""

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
