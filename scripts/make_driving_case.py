"""Regenerate ``pneumo_env/data/driving_case.csv`` or write any benchmark family member as CSV.

Without ``--family`` this writes the shipped synthetic 1800 s EGR driving case, the
deterministic stand-in :func:`pneumo_env.references.synthesize_driving_case` (seed 2007) at
10 Hz; it is member 2007 of the ``driving_thesis`` family, a seed outside the family's train
and test splits (the thesis's measured cycle, Figures 6.12-6.15, is not public).

With ``--family NAME`` it writes member ``--seed`` of that family (default duration unless
``--duration``) sampled every ``--dt`` seconds, e.g. a held-out cycle for another tool::

    python scripts/make_driving_case.py --family driving_smooth --seed 1000 \
        --duration 1800 --out smooth_1000.csv

The file reads back with :class:`pneumo_env.references.CsvProfile`. The script prints the
member's split (a warning when it is a TRAIN seed) and its fraction of time at zero.

Usage: ``python scripts/make_driving_case.py [--family NAME] [--seed S] [--duration D]
[--dt DT] [--out PATH]``
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from pneumo_env.benchmark import family_names, get_family
from pneumo_env.files import atomic_write
from pneumo_env.references import synthesize_driving_case

DEFAULT_OUT = Path(__file__).resolve().parents[1] / "pneumo_env" / "data" / "driving_case.csv"
SHIPPED_SEED = 2007


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--family", choices=family_names(), help="write a member of this family")
    p.add_argument("--seed", type=int, default=SHIPPED_SEED, help="generator / member seed")
    p.add_argument("--duration", type=float, help="length [s] (default: 1800 or the family's)")
    p.add_argument("--dt", type=float, default=0.1, help="sample time of the file [s]")
    p.add_argument("--out", type=Path, help=f"output CSV (default without --family: {DEFAULT_OUT})")
    return p


def member(family: str, seed: int, duration_s: float | None, dt: float) -> np.ndarray:
    """Member ``seed`` of ``family`` from t = 0 to ``duration_s`` inclusive, every ``dt``."""
    fam = get_family(family)
    duration = fam.default_duration_s if duration_s is None else duration_s
    return fam.reference(seed, round(duration / dt) + 1, dt)


def main(argv: list[str] | None = None) -> Path:
    args = build_parser().parse_args(argv)
    if args.family is None:
        t, r = synthesize_driving_case(args.seed, args.duration or 1800.0, args.dt)
        out = args.out or DEFAULT_OUT
        label = f"synthesize_driving_case(seed={args.seed})"
    else:
        if args.out is None:
            raise SystemExit("--family needs --out (the shipped CSV is not a family export)")
        r = member(args.family, args.seed, args.duration, args.dt)
        t = np.arange(r.size) * args.dt
        out = args.out
        split = get_family(args.family).split_of(args.seed)
        label = f"{args.family} member {args.seed} (split: {split or 'none'})"
        if split == "train":
            print(f"warning: seed {args.seed} is a TRAIN seed of {args.family}")
    out.parent.mkdir(parents=True, exist_ok=True)
    fmt = ("%.1f", "%.4f") if args.family is None else ("%.6f", "%.6f")
    with atomic_write(out) as fh:
        np.savetxt(fh, np.column_stack([t, r]), delimiter=",", fmt=fmt, header="time_s,reference",
                   comments="")  # fmt: skip
    zero = np.mean(r == 0.0)
    print(f"wrote {out}: {label}, {len(t)} rows, {t[-1]:.0f} s, {100 * zero:.0f} % at zero")
    return out


if __name__ == "__main__":
    main()
