"""Check the issue's goal for one agent against every controller, cell by cell.

Usage::

    python scripts/goal_check.py docs/scoreboard --agent agent:runs/x [--agent ...]
    python scripts/goal_check.py docs/scoreboard --add docs/scoreboard_oracle_fine \
        --agent oracle:configs/oracle/oracle_fine.yaml

Reads ``paired.csv`` and ``rows.csv`` of a suite output folder. For each agent and each
controller (every policy not named ``agent:``/``table:``), over the family × plant-set cells:
how many cells the agent is significantly better on both metrics (both paired 95 % intervals
below zero, the suite's ``better_on_both``), and how many it is significantly worse on error or
on openings (the interval above zero); then the goal's own count: the cells where it is
significantly better on both than every controller at once, per family, and the cells where
it is better on both than every one in the mean paired difference alone (not significant:
what more seeds could decide); then the same per family, all its plant sets pooled
(:func:`goal_families`). Then the agent's mean error / openings per minute per family
next to the best controller value of each metric in that family.

Also printed: the cells better in the mean binned by the seeds their weakest comparison would
need to be significant at its measured mean and spread (:func:`seeds_to_resolve`; a power
reading, e.g. to plan a run on more TEST seeds, 1010 onwards). ``--cells`` adds the family x
plant-set grid of what each cell misses (:func:`cell_grid`).

``--add FOLDER`` joins another suite folder's rows (the same seeds, e.g. the oracle's own
TEST run); a checked policy with no rows in ``paired.csv`` (any policy, e.g. the oracle; a
folder without ``paired.csv``, from a run of controllers and oracles only, has none) is
paired with the controllers from the rows, as the suite pairs its agents
(:func:`pneumo_env.evaluation.scoreboard.paired_rows`). The checked policies are not counted
among the controllers.
"""

from __future__ import annotations

import argparse
import collections
import csv
from pathlib import Path

import numpy as np
from scipy import stats as scipy_stats

from pneumo_env.evaluation.scoreboard import ERROR, OPENINGS, paired_rows
from pneumo_env.evaluation.scoreboard import LEARNED_PREFIXES as LEARNED
from pneumo_env.evaluation.stats import paired_comparison, t_quantile


def _read(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def numeric_rows(rows: list[dict]) -> list[dict]:
    """``rows.csv`` rows with integer seeds and float metrics (what the pairings read)."""
    return [
        {**r, "seed": int(r["seed"]), ERROR: float(r[ERROR]), OPENINGS: float(r[OPENINGS])}
        for r in rows
    ]


def goal_cells(
    paired: list[dict], agent: str, controllers: list[str], significant: bool = True
) -> dict:
    """{family: {plant set: True if ``agent`` is significantly better on both metrics than
    every controller of ``controllers`` in that cell}}; a cell missing a controller's pairing
    is False. ``significant=False``: better on both in the mean paired difference alone (the
    point estimate, whatever its 95 % interval), the count that more seeds could turn into
    the goal's."""
    cells: dict = collections.defaultdict(dict)
    for r in paired:
        if r["candidate"] == agent and r["baseline"] in controllers:
            if significant:
                ok = r["better_on_both"] == "True"
            else:
                ok = float(r[f"{ERROR}_diff"]) < 0.0 and float(r[f"{OPENINGS}_diff"]) < 0.0
            cells[(r["reference"], r["plant_set"])][r["baseline"]] = ok
    out: dict = collections.defaultdict(dict)
    for (family, plant_set), by in cells.items():
        out[family][plant_set] = len(by) == len(controllers) and all(by.values())
    return dict(out)


def goal_families(
    rows: list[dict], agent: str, controllers: list[str], significant: bool = True
) -> dict:
    """{family: True if ``agent`` is better on both metrics than every controller of
    ``controllers`` over the whole family}: each paired difference taken over all the family's
    episodes at once (paired by plant set and seed; ``rows`` with numeric metrics), and
    ``significant`` asks its 95 % interval to lie below zero, else only its mean. A family
    where a controller shares no episode with the agent is False. The suite's cells split a
    family by plant set; this is the same comparison over the family's 8 × 10 episodes, the
    issue's "beats every controller on the test split" read per family. With no
    ``controllers`` every family is False (nothing was beaten)."""
    by: dict = collections.defaultdict(dict)
    for r in rows:
        by[(r["reference"], r["policy"])][(r["plant_set"], r["seed"])] = r
    out = {}
    for family in dict.fromkeys(r["reference"] for r in rows if r["policy"] == agent):
        mine = by[(family, agent)]
        ok = bool(controllers)
        for c in controllers:
            theirs = by.get((family, c), {})
            keys = [k for k in mine if k in theirs]
            if not keys:
                ok = False
                continue
            for m in (ERROR, OPENINGS):
                pc = paired_comparison(
                    {k: mine[k][m] for k in keys}, {k: theirs[k][m] for k in keys}
                )
                ok &= pc.difference.mean < 0.0 and (pc.significant or not significant)
        out[family] = ok
    return out


def seeds_to_resolve(diff: float, half_width: float, n: int, cap: int = 10_000) -> int:
    """The fewest seeds at which a paired mean difference ``diff`` with the spread its 95 %
    interval ``half_width`` over ``n`` seeds implies (s = half_width·√n / t_{n−1}) would have
    an interval excluding zero, t_{m−1}·s/√m < |diff|; ``n`` if it already does, ``cap`` if no
    m below it does (e.g. a zero difference). A power reading at the measured effect, not a
    promise: the next seeds have their own mean."""
    if half_width < abs(diff):
        return n
    if diff == 0.0 or n < 2:
        return cap
    s = half_width * np.sqrt(n) / t_quantile(0.95, n - 1)
    m = np.arange(n + 1, min(cap, _T95.size))
    ok = np.flatnonzero(_T95[m - 1] * s / np.sqrt(m) < abs(diff))
    return int(m[ok[0]]) if ok.size else cap


_T95 = np.r_[np.nan, scipy_stats.t.ppf(0.975, np.arange(1, 10_000))]
"""t_{0.975, dof} by dof (index 0 unused), for :func:`seeds_to_resolve`."""


def resolve_counts(paired: list[dict], agent: str, controllers: list[str]) -> dict:
    """{cell: seeds its weakest comparison needs} over the cells where ``agent`` is better on
    both than every controller in the mean paired difference: the largest
    :func:`seeds_to_resolve` over the controllers and both metrics."""
    need: dict = collections.defaultdict(int)
    mean_ok = goal_cells(paired, agent, controllers, significant=False)
    for r in paired:
        if r["candidate"] != agent or r["baseline"] not in controllers:
            continue
        if not mean_ok.get(r["reference"], {}).get(r["plant_set"], False):
            continue
        key = (r["reference"], r["plant_set"])
        for m in (ERROR, OPENINGS):
            n = seeds_to_resolve(float(r[f"{m}_diff"]), float(r[f"{m}_diff_ci"]), int(r["seeds"]))
            need[key] = max(need[key], n)
    return dict(need)


ABBREV = {"pid": "P", "fuzzy_i": "F", "p_feedforward": "X", "gain_scheduled": "G",
          "resistance_feedforward": "R"}  # fmt: skip
"""One letter per controller for :func:`cell_grid` (others: their first letter)."""


def cell_grid(paired: list[dict], agent: str, controllers: list[str]) -> dict:
    """{family: {plant set: what stands between the cell and the goal}}: "ok" when ``agent``
    is significantly better on both than every controller there; else, per controller not
    beaten significantly on a metric, its letter (:data:`ABBREV`) and ``e`` (error) or ``o``
    (openings) — upper-case when the agent is significantly *worse* on it, lower-case when the
    interval holds zero. E.g. ``Re fo``: significantly worse on error than the resistance
    feedforward, openings not resolved against fuzzy-I."""
    marks: dict = collections.defaultdict(list)
    for r in paired:
        if r["candidate"] != agent or r["baseline"] not in controllers:
            continue
        key = (r["reference"], r["plant_set"])
        marks.setdefault(key, [])
        letter = ABBREV.get(r["baseline"], r["baseline"][:1].upper())
        for m, tag in ((ERROR, "e"), (OPENINGS, "o")):
            d, hw = float(r[f"{m}_diff"]), float(r[f"{m}_diff_ci"])
            if d + hw < 0.0:
                continue
            marks[key].append(letter + tag if d - hw > 0.0 else letter.lower() + tag)
    out: dict = collections.defaultdict(dict)
    for (family, plant_set), m in marks.items():
        out[family][plant_set] = " ".join(m) or "ok"
    return dict(out)


def _count(cells: dict) -> str:
    """'N of M cells (family n/m, ...)' for a :func:`goal_cells` result."""
    n_ok = sum(sum(v.values()) for v in cells.values())
    n_cells = sum(len(v) for v in cells.values())
    per = ", ".join(f"{f} {sum(v.values())}/{len(v)}" for f, v in cells.items())
    return f"{n_ok} of {n_cells} cells ({per})"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folder", type=Path)
    p.add_argument("--agent", action="append", required=True)
    p.add_argument("--add", type=Path, action="append", default=[], metavar="FOLDER",
                   help="another suite folder whose rows.csv joins (same seeds)")  # fmt: skip
    p.add_argument("--cells", action="store_true",
                   help="print the family x plant-set grid of what each cell misses")  # fmt: skip
    args = p.parse_args()
    paired_csv = args.folder / "paired.csv"  # absent when the suite ran no agent or table
    paired = _read(paired_csv) if paired_csv.exists() else []
    rows = _read(args.folder / "rows.csv")
    for extra in args.add:
        rows += _read(extra / "rows.csv")
    policies = sorted({r["policy"] for r in rows})
    for agent in args.agent:
        if agent not in policies:
            p.error(f"--agent {agent!r} is not in the rows; their policies: {policies}")
    controllers = list(
        dict.fromkeys(
            r["policy"] for r in rows
            if not r["policy"].startswith(LEARNED) and r["policy"] not in args.agent
        )
    )  # fmt: skip
    if not controllers:
        p.error(f"the rows of {args.folder} have no controller to compare with; --add the "
                "folder that has the controllers' rows on the same cells")  # fmt: skip
    numeric = numeric_rows(rows)
    for agent in args.agent:
        if not any(r["candidate"] == agent for r in paired):
            paired += [
                {k: str(v) for k, v in r.items()}
                for r in paired_rows(numeric, [agent], controllers)
            ]
    for agent in args.agent:
        print(f"\n### {agent}\n")
        head = "| controller | cells | better on both | worse: error | worse: openings |"
        print(head)
        print("|---|---|---|---|---|")
        for c in controllers:
            mine = [r for r in paired if r["candidate"] == agent and r["baseline"] == c]
            if not mine:
                continue

            def worse(r, m):
                return float(r[f"{m}_diff"]) - float(r[f"{m}_diff_ci"]) > 0

            both = sum(r["better_on_both"] == "True" for r in mine)
            we = sum(worse(r, "mean_abs_error_pct") for r in mine)
            wo = sum(worse(r, "openings_per_min") for r in mine)
            print(f"| {c} | {len(mine)} | {both} | {we} | {wo} |")
        print()
        for significant, label in (
            (True, "better on both than every controller at once"),
            (False, "the same in the mean paired difference only"),
        ):
            print(f"{label}: {_count(goal_cells(paired, agent, controllers, significant))}")
        need = resolve_counts(paired, agent, controllers)
        n_now = max((int(r["seeds"]) for r in paired if r["candidate"] == agent), default=0)
        bins = [("now", sum(v <= n_now for v in need.values()))]
        bins += [(f"<= {b}", sum(max(lo, n_now) < v <= b for v in need.values()))
                 for lo, b in ((0, 20), (20, 40), (40, 100), (100, 1000)) if b > n_now]  # fmt: skip
        bins.append(("more", sum(v > 1000 for v in need.values())))
        print(f"those {len(need)} cells by the seeds their weakest comparison needs to be "
              "significant at its measured mean and spread: "
              + ", ".join(f"{k}: {v}" for k, v in bins))  # fmt: skip
        if args.cells:
            grid = cell_grid(paired, agent, controllers)
            plants = list(dict.fromkeys(p for v in grid.values() for p in v))
            print("\n| family | " + " | ".join(plants) + " |")
            print("|---" * (len(plants) + 1) + "|")
            for f, v in grid.items():
                print(f"| {f} | " + " | ".join(v.get(p, "") for p in plants) + " |")
            print("\n(ok: significantly better on both than every controller; otherwise the "
                  "controllers not beaten significantly, " + ", ".join(
                      f"{k}={c}" for c, k in ABBREV.items() if c in controllers)
                  + ", on e(rror) / o(penings); upper-case: significantly worse)\n")  # fmt: skip
        for significant, label in ((True, "significantly"), (False, "in the mean only")):
            fams = goal_families(numeric, agent, controllers, significant)
            ok = [f for f, v in fams.items() if v]
            print(
                f"families (all plant sets pooled) better on both than every controller, "
                f"{label}: {len(ok)} of {len(fams)}; not: "
                + (", ".join(f for f, v in fams.items() if not v) or "none")
            )
        fam: dict = collections.defaultdict(lambda: collections.defaultdict(list))
        for r in rows:
            fam[r["reference"]][r["policy"]].append(
                (float(r["mean_abs_error_pct"]), float(r["openings_per_min"])))  # fmt: skip
        print(f"\n| family | {agent} | lowest controller error | fewest controller openings |")
        print("|---|---|---|---|")
        for f, pols in fam.items():
            if agent not in pols:
                continue
            m = {k: np.mean(v, axis=0) for k, v in pols.items()}
            e, o = m[agent]
            be = min((m[c][0], c) for c in controllers if c in m)
            bo = min((m[c][1], c) for c in controllers if c in m)
            print(f"| {f} | {e:.2f} / {o:.0f} | {be[0]:.2f} ({be[1]}) | {bo[0]:.0f} ({bo[1]}) |")


if __name__ == "__main__":
    main()
