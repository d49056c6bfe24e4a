"""Regenerate ``pneumo_env/data/driving_case.csv``, the synthetic 1800 s EGR driving case.

The thesis's measured cycle (Figures 6.12-6.15) is not public; this writes the deterministic
synthetic stand-in of :func:`pneumo_env.references.synthesize_driving_case` at 10 Hz.

Usage: ``python scripts/make_driving_case.py [--seed 2007] [--out PATH]``
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from pneumo_env.files import atomic_write
from pneumo_env.references import synthesize_driving_case

DEFAULT_OUT = Path(__file__).resolve().parents[1] / "pneumo_env" / "data" / "driving_case.csv"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=2007, help="generator seed")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output CSV")
    args = parser.parse_args()
    t, r = synthesize_driving_case(seed=args.seed)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with atomic_write(args.out) as fh:
        np.savetxt(
            fh,
            np.column_stack([t, r]),
            delimiter=",",
            fmt=("%.1f", "%.4f"),
            header="time_s,reference",
            comments="",
        )
    zero = np.mean(r == 0.0)
    print(f"wrote {args.out}: {len(t)} rows, {t[-1]:.0f} s, {100 * zero:.0f} % of the time at zero")


if __name__ == "__main__":
    main()
