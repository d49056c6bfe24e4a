"""Summarise a suite's rows.csv: each policy's mean error and openings, overall and per
plant set, and how often each agent is better than each controller on both at once.

Usage: ``python scripts/pareto_summary.py results/validation2/rows.csv``
"""

from __future__ import annotations

import argparse
import collections
import csv

import numpy as np

from pneumo_env.evaluation.scoreboard import default_comparison


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("rows")
    args = p.parse_args()
    with open(args.rows, newline="") as fh:
        rows = list(csv.DictReader(fh))
    policies = list(dict.fromkeys(r["policy"] for r in rows))
    plants = list(dict.fromkeys(r["plant_set"] for r in rows))
    print("| policy | mean abs. error [% stroke] | openings/min | " + " | ".join(plants) + " |")
    print("|---|---|---|" + "---|" * len(plants))
    for pol in policies:
        mine = [r for r in rows if r["policy"] == pol]
        err = np.mean([float(r["mean_abs_error_pct"]) for r in mine])
        ops = np.mean([float(r["openings_per_min"]) for r in mine])
        cells = []
        for plant in plants:
            sub = [r for r in mine if r["plant_set"] == plant]
            e = np.mean([float(r["mean_abs_error_pct"]) for r in sub])
            o = np.mean([float(r["openings_per_min"]) for r in sub])
            cells.append(f"{e:.3f} / {o:.0f}")
        print(f"| {pol} | {err:.3f} | {ops:.0f} | " + " | ".join(cells) + " |")
    by: dict = collections.defaultdict(dict)
    for r in rows:
        key = (r["reference"], r["plant_set"], r["seed"])
        by[key][r["policy"]] = (float(r["mean_abs_error_pct"]), float(r["openings_per_min"]))
    agents, classic = default_comparison(policies)
    print()
    print("| agent | " + " | ".join(f"better on both than {c}" for c in classic) + " |")
    print("|---|" + "---|" * len(classic))
    for a in agents:
        cells = []
        for c in classic:
            both = sum(1 for v in by.values() if v[a][0] < v[c][0] and v[a][1] < v[c][1])
            cells.append(f"{both}/{len(by)}")
        print(f"| {a} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
