"""The evaluation CLI and runner on a shortened cycle."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from baselines import make_policy
from pneumo_env.evaluation.plots import zoom_windows
from pneumo_env.evaluation.runner import run_episode
from pneumo_env.evaluation.thesis_cli import main


def test_cli_writes_table_and_pngs(tmp_path: Path) -> None:
    out = tmp_path / "eval"
    argv = ["--policies", "pid", "p_feedforward", "--scenarios", "driving", "steps",
            "robustness", "--duration", "20", "--robustness-duration", "4",
            "--out", str(out), "--no-progress"]  # fmt: skip
    assert main(argv) == 0
    table = (out / "table.md").read_text()
    assert "| pid |" in table and "| p_feedforward |" in table and "thesis PID" in table
    for name in ("driving_nominal_cycle.png", "driving_nominal_openings.png", "steps.png",
                 "robustness.png"):  # fmt: skip
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name
    for name in ("driving_nominal.csv", "steps.csv", "robustness.csv"):
        assert (out / name).stat().st_size > 0
    record = json.loads((out / "run.json").read_text())
    assert record["seeds"] == [0, 1, 2] and record["policies"][0]["controller"] == "pid"


def test_runner_records_openings_and_positions() -> None:
    tr = run_episode(make_policy("p_feedforward"), n_steps=700)
    assert len(tr.time_s) == 701 and tr.time_s[-1] == 14.0
    assert tr.supply_openings.sum() > 0 and np.all(tr.position >= 0)


def test_zoom_windows_find_the_features() -> None:
    t = np.arange(0, 100, 0.02)
    r = np.zeros_like(t)
    r[(t > 20) & (t < 40)] = 0.8  # rise at 20 s, fall at 40 s
    r[(t > 60) & (t < 80)] = 0.4 + 0.1 * (np.floor(t[(t > 60) & (t < 80)]) % 2)
    w = zoom_windows(t, r)
    assert w["rapid increase"][0] < 20 < w["rapid increase"][1]
    assert w["rapid decrease"][0] < 40 < w["rapid decrease"][1]
    assert 60 <= sum(w["alternating"]) / 2 <= 80


def test_progress_bar_runs(capsys) -> None:
    tr = run_episode(make_policy("pid"), n_steps=1200, progress=True)
    assert len(tr.position) == 1201
    assert "pid" in capsys.readouterr().err  # tqdm writes its bar to stderr
