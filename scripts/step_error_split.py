"""Where a policy's error on a step reference comes from: the mean |error| by time since the
last reference change (transient against holding).

Usage::

    python scripts/step_error_split.py --policies fuzzy_i agent:v1_dagger_feat300_ppo \
        [--reference step_ladder] [--plants nominal default] [--seeds 9000 9001 9002]

Default seeds are validation seeds (9000-9002), never the TEST split. One line per policy and
plant set: the mean |error| [% stroke] over the episode, then within each band of time since
the last change of the reference, with that band's share of the summed error.
"""

from __future__ import annotations

import argparse

import numpy as np

BANDS_S = ((0.0, 0.5), (0.5, 2.0), (2.0, np.inf))
"""Bands of time since the last reference change [s]."""


def time_since_change(reference: np.ndarray, dt: float) -> np.ndarray:
    """(steps, n) seconds since the reference last changed (by more than 1e-6); a change at
    period k counts as 0 at k."""
    changed = np.ones_like(reference, dtype=bool)
    changed[1:] = np.abs(np.diff(reference, axis=0)) > 1e-6
    since = np.empty_like(reference)
    count = np.zeros(reference.shape[1])
    for k in range(reference.shape[0]):
        count = np.where(changed[k], 0.0, count + 1.0)
        since[k] = count
    return since * dt


def main(argv: list[str] | None = None) -> int:
    from pneumo_env.evaluation.suite import Job, job_traces

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--policies", nargs="+", required=True)
    p.add_argument("--reference", default="step_ladder")
    p.add_argument("--plants", nargs="+", default=["nominal", "default"])
    p.add_argument("--seeds", nargs="+", type=int, default=[9000, 9001, 9002])
    args = p.parse_args(argv)
    head = " | ".join(f"{lo:g}-{hi:g} s: mean (share)" for lo, hi in BANDS_S)
    print(f"| policy | plant set | mean abs. error [% stroke] | {head} |")
    print("|---|---|---|" + "---|" * len(BANDS_S))
    for policy in args.policies:
        for plant in args.plants:
            tr = job_traces(Job(policy, args.reference, plant, tuple(args.seeds)))
            err = 100.0 * np.abs(tr.reference - tr.position)
            since = time_since_change(tr.reference, float(tr.time_s[1] - tr.time_s[0]))
            cells = []
            for lo, hi in BANDS_S:
                band = (since >= lo) & (since < hi)
                cells.append(f"{err[band].mean():.3f} ({err[band].sum() / err.sum():.2f})")
            print(f"| {policy} | {plant} | {err.mean():.3f} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
