"""The README's results tables restate the committed scoreboard (docs/scoreboard/rows.csv).

A new scoreboard run that changes a number fails here until the README says the same."""

from __future__ import annotations

import csv
import json
import re
from collections import defaultdict
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
ROWS = ROOT / "docs" / "scoreboard" / "rows.csv"

pytestmark = pytest.mark.skipif(not ROWS.exists(), reason="needs the checkout's docs/")


def _results_section() -> str:
    text = README.read_text(encoding="utf-8")
    start = text.index("## Results on the benchmark suite")
    return text[start : text.index("\n## ", start + 1)]


def _means(key: tuple[str, ...]) -> dict[tuple, tuple[float, float]]:
    acc: dict[tuple, list[tuple[float, float]]] = defaultdict(list)
    with open(ROWS, newline="") as fh:
        for r in csv.DictReader(fh):
            k = tuple(r[c] for c in key)
            acc[k].append((float(r["mean_abs_error_pct"]), float(r["openings_per_min"])))
    return {k: tuple(np.mean(v, axis=0)) for k, v in acc.items()}


def _policy(cell: str) -> str:
    """The scoreboard's name of a README cell: a controller, or a shipped agent, named in the
    scoreboard as it was evaluated (``suite_scores.json``: by name or by its run folder)."""
    cell = cell.strip()
    m = re.match(r"agent `([^`]+)`", cell)
    name = m.group(1) if m else cell
    if not (m or name.startswith("v1_")):
        return cell
    scores = ROOT / "agents" / "shipped" / name / "suite_scores.json"
    if scores.is_file():
        return json.loads(scores.read_text())["evaluated_as"]
    return f"agent:{name}"


def test_suite_means_table_matches_the_scoreboard() -> None:
    means = _means(("policy",))
    lines = re.findall(r"^\| (.+?) \| (\d+\.\d{3}) \| (\d+) \|$", _results_section(), re.M)
    assert len(lines) >= 11, "the suite-means table was not found"
    for name, err, ops in lines:
        e, o = means[(_policy(name),)]
        assert float(err) == pytest.approx(e, abs=5e-4), name
        assert int(ops) == pytest.approx(o, abs=0.5), name


def test_per_family_table_matches_the_scoreboard() -> None:
    section = _results_section()
    header = next(x for x in section.splitlines() if x.startswith("| family |"))
    names = [_policy(c) for c in header.strip("|").split("|")[1:]]
    means = _means(("reference", "policy"))
    rows = [x for x in section.splitlines() if re.match(r"^\| [a-z_]+ \| [\d.]+ / \d", x)]
    assert len(rows) == 8, "expected one row per reference family"
    for line in rows:
        fam, *cells = [c.strip() for c in line.strip("|").split("|")]
        for name, cell in zip(names, cells, strict=True):
            err, ops = (float(v) for v in cell.split(" / "))
            e, o = means[(fam, name)]
            assert err == pytest.approx(e, abs=5e-3), (fam, name)
            assert ops == pytest.approx(o, abs=0.5), (fam, name)
