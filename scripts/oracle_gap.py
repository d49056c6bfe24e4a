"""How much of the gap between a controller and the lookahead oracle each policy closes.

Usage::

    python scripts/oracle_gap.py docs/scoreboard_oracle/rows.csv docs/scoreboard/rows.csv \\
        --family driving_smooth --base fuzzy_i

Reads one or more suite ``rows.csv`` files (a row is identified by policy, reference, plant
set and seed; the first file's row wins), keeps the cells (plant set, seed) of ``--family``
that the oracle ran, and prints per policy the mean abs. error and openings per minute over
those cells and the share of the base–oracle gap it closes on each metric:
(base − policy) / (base − oracle); 100 % is the oracle's value, below 0 worse than the base.
"""

from __future__ import annotations

import argparse
import csv

import numpy as np


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("rows", nargs="+")
    p.add_argument("--family", default="driving_smooth")
    p.add_argument("--base", default="fuzzy_i")
    p.add_argument("--oracle", default="oracle")
    args = p.parse_args()
    by: dict[tuple[str, str, str], dict[str, float]] = {}
    for path in args.rows:
        with open(path, newline="") as fh:
            for r in csv.DictReader(fh):
                if r["reference"] != args.family:
                    continue
                key = (r["policy"], r["plant_set"], r["seed"])
                by.setdefault(key, {"e": float(r["mean_abs_error_pct"]),
                                    "o": float(r["openings_per_min"])})  # fmt: skip
    cells = sorted({(ps, s) for (pol, ps, s) in by if pol == args.oracle})
    if not cells:
        raise SystemExit(f"no {args.oracle!r} rows for family {args.family!r}")
    policies = sorted({pol for (pol, _, _) in by})
    means = {}
    for pol in policies:
        if all((pol, ps, s) in by for ps, s in cells):
            means[pol] = tuple(
                float(np.mean([by[(pol, ps, s)][m] for ps, s in cells])) for m in ("e", "o")
            )
    base, oracle = means[args.base], means[args.oracle]
    plants = sorted({ps for ps, _ in cells})
    print(f"{args.family}, plant sets {plants}, {len(cells)} episodes each")
    print("| policy | mean abs. error [% stroke] | openings/min | gap closed: error | openings |")
    print("|---|---|---|---|---|")
    for pol, (e, o) in sorted(means.items(), key=lambda t: t[1][0]):
        ge = 100 * (base[0] - e) / (base[0] - oracle[0])
        go = 100 * (base[1] - o) / (base[1] - oracle[1])
        print(f"| {pol} | {e:.3f} | {o:.0f} | {ge:.0f} % | {go:.0f} % |")


if __name__ == "__main__":
    main()
