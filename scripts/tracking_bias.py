"""Does a policy lead or lag? Its signed error while the reference rises, falls and holds.

Usage::

    python scripts/tracking_bias.py --policies resistance_feedforward agent:v1_dagger_polish_ppo \
        [--reference random_walk] [--plants nominal default harsh] \
        [--seeds 9000 9001 9002 9003 9004] [--steps 3000]

Default seeds are validation seeds (9000-9004), never the TEST split. Runs each policy through
the suite's episode runner (:func:`pneumo_env.evaluation.suite.job_traces`, the scoreboard's
episodes bit for bit) and splits its samples by what the reference did in that period: rose,
fell or stood still (a change of more than 1e-6 of stroke). One line per policy and plant set:
the mean |e| and the mean signed *lead* in each part, in % of stroke, where the lead is the
error in the direction of the reference's motion (x − r while it rises, r − x while it falls):
positive = ahead of the reference (overshooting it), negative = behind it (lagging). While the
reference holds, the signed value is x − r.
"""

from __future__ import annotations

import argparse

import numpy as np

MOTION_TOL = 1e-6
"""A change of the reference within one period larger than this is a motion [fraction of stroke]."""


def motion_split(
    reference: np.ndarray, position: np.ndarray
) -> dict[str, tuple[float, float, float]]:
    """{"rise" | "fall" | "hold": (share of samples, mean |e|, mean lead)} over ``(steps, n)``
    (or ``(steps,)``) arrays in fractions of stroke; errors in % of stroke. The reference's
    change into sample k (k = 0: none) decides the part; a part without samples is NaN."""
    r = np.asarray(reference, dtype=np.float64)
    x = np.asarray(position, dtype=np.float64)
    if r.shape != x.shape:
        raise ValueError(f"reference shape {r.shape} and position shape {x.shape} differ")
    change = np.zeros_like(r)
    change[1:] = r[1:] - r[:-1]
    e = 100.0 * (x - r)
    parts = {
        "rise": (change > MOTION_TOL, e),
        "fall": (change < -MOTION_TOL, -e),
        "hold": (np.abs(change) <= MOTION_TOL, e),
    }
    out = {}
    for name, (mask, lead) in parts.items():
        n = int(mask.sum())
        if n == 0:
            out[name] = (0.0, float("nan"), float("nan"))
        else:
            out[name] = (n / r.size, float(np.abs(e[mask]).mean()), float(lead[mask].mean()))
    return out


def main(argv: list[str] | None = None) -> int:
    from pneumo_env.evaluation.suite import Job, job_traces

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--policies", nargs="+", required=True)
    p.add_argument("--reference", default="random_walk")
    p.add_argument("--plants", nargs="+", default=["nominal", "default", "harsh"])
    p.add_argument("--seeds", nargs="+", type=int, default=[9000, 9001, 9002, 9003, 9004])
    p.add_argument("--steps", type=int, default=None, help="PWM periods (default: the family's)")
    args = p.parse_args(argv)
    if args.steps is not None and args.steps < 2:
        p.error(f"--steps {args.steps}: must be >= 2")
    print(f"reference {args.reference}, seeds {args.seeds}, steps {args.steps or 'default'}; "
          "|e| / lead in % of stroke (lead > 0: ahead of the reference's motion)")  # fmt: skip
    print("\n| policy | plant set | mean abs(e) | rising: share, abs(e), lead "
          "| falling: share, abs(e), lead | holding: share, abs(e), x - r |")  # fmt: skip
    print("|---|---|---|---|---|---|")
    for policy in args.policies:
        for plant in args.plants:
            job = Job(policy, args.reference, plant, tuple(args.seeds), steps=args.steps)
            tr = job_traces(job)
            split = motion_split(tr.reference, tr.position)
            mean = 100.0 * float(np.abs(tr.position - tr.reference).mean())
            cells = [f"{s:.2f}, {a:.3f}, {b:+.3f}" for s, a, b in split.values()]
            print(f"| {policy} | {plant} | {mean:.3f} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
