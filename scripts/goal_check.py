"""Check the issue's goal for one agent against every controller, cell by cell.

Usage::

    python scripts/goal_check.py docs/scoreboard --agent agent:runs/x [--agent ...]

Reads ``paired.csv`` and ``rows.csv`` of a suite output folder. For each agent and each
controller (every policy not named ``agent:``/``table:``), over the family × plant-set cells:
how many cells the agent is significantly better on both metrics (both paired 95 % intervals
below zero, the suite's ``better_on_both``), and how many it is significantly worse on error or
on openings (the interval above zero). Then the agent's mean error / openings per minute per
family next to the best controller value of each metric in that family.
"""

from __future__ import annotations

import argparse
import collections
import csv
from pathlib import Path

import numpy as np

from pneumo_env.evaluation.scoreboard import LEARNED_PREFIXES as LEARNED


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folder", type=Path)
    p.add_argument("--agent", action="append", required=True)
    args = p.parse_args()
    with open(args.folder / "paired.csv", newline="") as fh:
        paired = list(csv.DictReader(fh))
    with open(args.folder / "rows.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    controllers = list(
        dict.fromkeys(r["policy"] for r in rows if not r["policy"].startswith(LEARNED))
    )
    learned = sorted({r["policy"] for r in rows if r["policy"].startswith(LEARNED)})
    for agent in args.agent:
        if agent not in learned:
            p.error(
                f"--agent {agent!r} is not in {args.folder / 'rows.csv'}; its agents: {learned}"
            )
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
