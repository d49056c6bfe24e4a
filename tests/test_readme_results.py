"""The README's results tables restate the committed scoreboard (docs/scoreboard/rows.csv).

A new scoreboard run that changes a number fails here until the README says the same."""

from __future__ import annotations

import csv
import importlib.util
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


def _script(name: str):
    """scripts/<name>.py as a module (the scripts are not a package)."""
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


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


def test_forty_seed_claims_restate_their_scoreboard() -> None:
    """The README's 40-seed bullet (goal cells, cells behind in the mean) restates
    docs/scoreboard_seeds40 as scripts/goal_check.py counts it."""
    folder = ROOT / "docs" / "scoreboard_seeds40"
    goal_check = _script("goal_check")
    with open(folder / "paired.csv", newline="") as fh:
        paired = list(csv.DictReader(fh))
    with open(folder / "rows.csv", newline="") as fh:
        assert {int(r["seed"]) for r in csv.DictReader(fh)} == set(range(1000, 1040))
    controllers = ["pid", "fuzzy_i", "p_feedforward", "gain_scheduled", "resistance_feedforward"]
    text = " ".join(README.read_text(encoding="utf-8").split())
    m = re.search(r"rises to \*\*(\d+) of 64 cells\*\* for `v1_dagger_polish_ppo` \(\d+ at 10 "
                  r"seeds\) and (\d+) for `v1_dagger_anchor_ppo`.*?\*\*(\d+) and (\d+) cells stay "
                  r"behind a controller in the mean\*\*", text)  # fmt: skip
    assert m, "the 40-seed bullet was not found"
    for i, name in enumerate(("v1_dagger_polish_ppo", "v1_dagger_anchor_ppo")):
        agent = _policy(f"agent `{name}`")
        met = goal_check.goal_cells(paired, agent, controllers)
        mean = goal_check.goal_cells(paired, agent, controllers, significant=False)
        assert int(m.group(1 + i)) == sum(sum(v.values()) for v in met.values()), name
        assert int(m.group(3 + i)) == 64 - sum(sum(v.values()) for v in mean.values()), name


def test_goal_two_at_forty_seeds_restates_oracle_gap() -> None:
    """The README's 40-seed goal-2 bullet (shares of the fuzzy-I–oracle gap on
    driving_smooth and their bootstrap intervals) restates scripts/oracle_gap.py on the
    committed rows, seed 0, 2000 resamples."""
    oracle_gap = _script("oracle_gap")
    docs = ROOT / "docs"
    paths = [str(docs / f / "rows.csv") for f in
             ("scoreboard_oracle", "scoreboard_oracle_seeds40", "scoreboard_seeds40")]  # fmt: skip
    by = oracle_gap.read_cells(paths, "driving_smooth")
    cells = sorted({(ps, s) for (pol, ps, s) in by if pol == "oracle"})
    assert len(cells) == 80
    arrays = oracle_gap.policy_arrays(by, cells)
    base, oracle = arrays["fuzzy_i"], arrays["oracle"]
    text = " ".join(README.read_text(encoding="utf-8").split())
    m = re.search(r"`v1_dagger_polish_ppo` closes \*\*(\d+) % of the fuzzy-I–oracle gap on "
                  r"error \(95 % bootstrap interval (\d+)-(\d+) %\) and (\d+) % on openings "
                  r"\((\d+)-(\d+) %\)\*\*", text)  # fmt: skip
    assert m, "the 40-seed goal-2 bullet was not found"
    v = arrays[_policy("agent `v1_dagger_polish_ppo`")]
    share = oracle_gap.gap_shares(v, base, oracle)
    bs = oracle_gap.bootstrap_shares(v, base, oracle, [ps for ps, _ in cells], 2000, 0)
    lo, hi = np.percentile(bs, [2.5, 97.5], axis=0)
    got = [share[0], lo[0], hi[0], share[1], lo[1], hi[1]]
    assert [int(g) for g in m.groups()] == [int(round(x)) for x in got]
