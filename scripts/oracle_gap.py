"""How much of the gap between a controller and the lookahead oracle each policy closes.

Usage::

    python scripts/oracle_gap.py docs/scoreboard_oracle/rows.csv docs/scoreboard/rows.csv \\
        --family driving_smooth --base fuzzy_i [--bootstrap 2000 --seed 0]

Reads one or more suite ``rows.csv`` files (a row is identified by policy, reference, plant
set and seed; the first file's row wins), keeps the cells (plant set, seed) of ``--family``
that the oracle ran, and prints per policy the mean abs. error and openings per minute over
those cells and the share of the base–oracle gap it closes on each metric:
(base − policy) / (base − oracle); 100 % is the oracle's value, below 0 worse than the base.

With ``--bootstrap N`` each share also gets a 95 % percentile interval: N resamples of the
seeds with replacement within each plant set (the same seeds for every policy, so the
pairing of base, oracle and policy on one episode is kept), the shares recomputed on each,
and the fraction of resamples in which the policy closes at least half the gap on both
metrics at once. The resamples come from ``numpy.random.default_rng(--seed)``.
"""

from __future__ import annotations

import argparse
import csv

import numpy as np

METRICS = ("e", "o")
"""Mean abs. error [% stroke] and openings per minute, the two columns the shares are of."""


def read_cells(paths: list[str], family: str) -> dict[tuple[str, str, str], dict[str, float]]:
    """(policy, plant set, seed) -> {"e": error, "o": openings} of ``family``'s rows."""
    by: dict[tuple[str, str, str], dict[str, float]] = {}
    for path in paths:
        with open(path, newline="") as fh:
            for r in csv.DictReader(fh):
                if r["reference"] != family:
                    continue
                key = (r["policy"], r["plant_set"], r["seed"])
                by.setdefault(key, {"e": float(r["mean_abs_error_pct"]),
                                    "o": float(r["openings_per_min"])})  # fmt: skip
    return by


def policy_arrays(by, cells) -> dict[str, np.ndarray]:
    """Policy -> (len(cells), 2) array of its error and openings on ``cells``, for the
    policies that ran every cell."""
    policies = sorted({pol for (pol, _, _) in by})
    return {
        pol: np.array([[by[(pol, ps, s)][m] for m in METRICS] for ps, s in cells])
        for pol in policies
        if all((pol, ps, s) in by for ps, s in cells)
    }


def gap_shares(values: np.ndarray, base: np.ndarray, oracle: np.ndarray) -> np.ndarray:
    """(..., 2) shares [%] of the base–oracle gap closed, from per-cell (..., cells, 2)
    arrays (means over the cells axis)."""
    b, o, v = base.mean(-2), oracle.mean(-2), values.mean(-2)
    return 100.0 * (b - v) / (b - o)


def bootstrap_shares(
    values: np.ndarray, base: np.ndarray, oracle: np.ndarray, groups: list[str], n: int, seed: int
) -> np.ndarray:
    """(n, 2) gap shares of ``n`` resamples: within each group (plant set) the cells are
    drawn with replacement, the same draw for policy, base and oracle."""
    rng = np.random.default_rng(seed)
    groups_arr = np.asarray(groups)
    members = [np.flatnonzero(groups_arr == g) for g in sorted(set(groups))]
    idx = np.concatenate(
        [m[rng.integers(0, len(m), size=(n, len(m)))] for m in members], axis=1
    )  # (n, cells)
    return gap_shares(values[idx], base[idx], oracle[idx])


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("rows", nargs="+")
    p.add_argument("--family", default="driving_smooth")
    p.add_argument("--base", default="fuzzy_i")
    p.add_argument("--oracle", default="oracle")
    p.add_argument("--bootstrap", type=int, default=0, metavar="N",
                   help="resamples for 95 %% intervals of the shares (0: none)")  # fmt: skip
    p.add_argument("--seed", type=int, default=0, help="seed of the resamples")
    args = p.parse_args(argv)
    if args.bootstrap < 0:
        raise SystemExit(f"--bootstrap={args.bootstrap} must be >= 0")
    by = read_cells(args.rows, args.family)
    cells = sorted({(ps, s) for (pol, ps, s) in by if pol == args.oracle})
    if not cells:
        raise SystemExit(f"no {args.oracle!r} rows for family {args.family!r}")
    arrays = policy_arrays(by, cells)
    if args.base not in arrays:
        raise SystemExit(f"--base {args.base!r} has no rows on every oracle cell")
    base, oracle = arrays[args.base], arrays[args.oracle]
    plants = sorted({ps for ps, _ in cells})
    print(f"{args.family}, plant sets {plants}, {len(cells)} episodes each")
    extra = ""
    if args.bootstrap:
        extra = " 95 % interval: error | openings | resamples >= 50 % on both |"
        print(f"(intervals: {args.bootstrap} resamples of the seeds within each plant set, "
              f"seed {args.seed})")  # fmt: skip
    print("| policy | mean abs. error [% stroke] | openings/min | gap closed: error | openings |"
          + extra)  # fmt: skip
    print("|---|---|---|---|---|" + ("---|---|---|" if args.bootstrap else ""))
    groups = [ps for ps, _ in cells]
    for pol, v in sorted(arrays.items(), key=lambda t: t[1][:, 0].mean()):
        ge, go = gap_shares(v, base, oracle)
        line = f"| {pol} | {v[:, 0].mean():.3f} | {v[:, 1].mean():.0f} | {ge:.0f} % | {go:.0f} % |"
        if args.bootstrap and pol not in (args.base, args.oracle):
            bs = bootstrap_shares(v, base, oracle, groups, args.bootstrap, args.seed)
            lo, hi = np.percentile(bs, [2.5, 97.5], axis=0)
            both = float(np.mean((bs >= 50.0).all(axis=1)))
            line += (f" {lo[0]:.0f} to {hi[0]:.0f} % | {lo[1]:.0f} to {hi[1]:.0f} % | "
                     f"{100 * both:.1f} % |")  # fmt: skip
        elif args.bootstrap:
            line += " | | |"
        print(line)


if __name__ == "__main__":
    main()
