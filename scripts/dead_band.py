"""Is there a dead band? Each policy's error where the reference stands still.

Usage::

    python scripts/dead_band.py --policies pid agent:v1_ppo_scratch agent:v1_dagger_ppo \\
        [--families step_ladder driving_smooth] [--plants nominal default] \\
        [--seeds 1000 ... 1009] \\
        [--settle 1.0] [--tol 1.0]

Runs each policy through the suite's own episode runner
(:func:`pneumo_env.evaluation.suite.job_traces`, the scoreboard's episodes bit for bit) and
keeps the *static* samples: the reference has not moved for ``--settle`` seconds. Prints, per
policy, over those samples: the share with |e| > ``--tol`` % of stroke, the mean |e|, and, where
the reference is at zero (r ≤ 0.02, the suite's zero band), the mean piston position — a
piston held open at zero reference is the dead band the v0 agents showed (docs/history_v0.md).
"""

from __future__ import annotations

import argparse

import numpy as np

from pneumo_env.evaluation.metrics import static_mask
from pneumo_env.evaluation.suite import Job, job_traces
from pneumo_env.policies import make_policy

ZERO_BAND = 0.02
"""The suite's zero band [fraction of stroke] (``metrics.REFERENCE_BANDS``)."""


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--policies", nargs="+", required=True)
    p.add_argument("--families", nargs="+", default=["step_ladder", "driving_smooth"])
    p.add_argument("--plants", nargs="+", default=["nominal", "default"])
    p.add_argument("--seeds", nargs="+", type=int, default=list(range(1000, 1010)))
    p.add_argument("--settle", type=float, default=1.0, help="seconds without change [s]")
    p.add_argument("--tol", type=float, default=1.0, help="error threshold [% of stroke]")
    args = p.parse_args(argv)
    if args.settle <= 0 or args.tol <= 0:
        p.error(f"--settle {args.settle} and --tol {args.tol} must be > 0")
    print(f"families {args.families}, plant sets {args.plants}, seeds {args.seeds}, "
          f"static = reference unchanged for {args.settle} s")  # fmt: skip
    print(f"\n| policy | static time with abs(e) > {args.tol} % | mean abs(e) when static [%] "
          "| mean position at zero reference [%] | openings/min when static |")  # fmt: skip
    print("|---|---|---|---|---|")
    for name in args.policies:
        above, err, zero_pos, ops, n_static = [], [], [], [], 0
        for family, plant in [(f, q) for f in args.families for q in args.plants]:
            tr = job_traces(Job(name, family, plant, tuple(args.seeds)), make_policy)
            period = float(tr.time_s[0])
            settle = int(round(args.settle / period))
            for i in range(tr.position.shape[1]):
                r, x = tr.reference[:, i], tr.position[:, i]
                m = static_mask(r, settle)
                e = 100.0 * np.abs(r - x)[m]
                n_static += int(m.sum())
                above.append(np.count_nonzero(e > args.tol))
                err.append(e.sum())
                z = m & (r <= ZERO_BAND)
                zero_pos.append((100.0 * x[z]).tolist())
                ops.append(int(tr.openings[m, i].sum()))
        minutes = n_static * period / 60.0
        zp = np.concatenate([np.asarray(v, dtype=float) for v in zero_pos])
        zp_text = f"{zp.mean():.2f}" if zp.size else "n/a"
        print(f"| {name} | {100.0 * sum(above) / n_static:.1f} % | {sum(err) / n_static:.3f} "
              f"| {zp_text} | {sum(ops) / minutes:.0f} |")  # fmt: skip


if __name__ == "__main__":
    main()
