"""Per reference family: each policy's mean error and openings (mean over plant sets and
seeds), from a suite's rows.csv. Usage: ``python scripts/family_table.py ROWS [POLICY ...]``."""

from __future__ import annotations

import argparse
import csv

import numpy as np


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("rows")
    p.add_argument("policies", nargs="*")
    args = p.parse_args()
    with open(args.rows, newline="") as fh:
        rows = list(csv.DictReader(fh))
    known = list(dict.fromkeys(r["policy"] for r in rows))
    unknown = [q for q in args.policies if q not in known]
    if unknown:
        raise SystemExit(f"no rows for {unknown}; the file's policies: {known}")
    policies = args.policies or known
    refs = list(dict.fromkeys(r["reference"] for r in rows))
    names = [q.removeprefix("agent:runs/").removeprefix("agent:") for q in policies]
    print("| family | " + " | ".join(names) + " |")
    print("|---|" + "---|" * len(policies))
    for ref in refs:
        cells = []
        for pol in policies:
            sub = [r for r in rows if r["reference"] == ref and r["policy"] == pol]
            e = np.mean([float(r["mean_abs_error_pct"]) for r in sub])
            o = np.mean([float(r["openings_per_min"]) for r in sub])
            cells.append(f"{e:.2f} / {o:.0f}")
        print(f"| {ref} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
