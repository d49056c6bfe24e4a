"""Validation of seed ensembles that combine the members' *clipped* actions (not one network).

``python -m agents.ensemble`` merges k PPO agents into one network whose action is
clip(mean of the members' action means). This script scores the alternatives that a single
``MlpPolicy`` cannot express: the mean or the median of the members' clipped actions, each
member run through its exported actor. Same episodes as ``pneumo-env evaluate`` with the
given plant sets, seeds and steps (default: the validation split, 60 s on nominal, default and
harsh, seeds 9000-9002, all families).

Usage::

    python scripts/ensemble_actions.py --members runs/a runs/b runs/c --out /tmp/val/ens
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

COMBINES = ("mean", "median")


class ClippedEnsemble:
    """Mean or median of the members' clipped deterministic actions."""

    def __init__(self, members: list[str], combine: str) -> None:
        from pneumo_env.policies import make_policy

        if combine not in COMBINES:
            raise ValueError(f"combine={combine!r} must be one of {COMBINES}")
        self.members = [make_policy(f"agent:{m}") for m in members]
        kwargs = [m.env_kwargs for m in self.members]
        if any(k != kwargs[0] for k in kwargs):
            raise ValueError("ensemble members observe different env options")
        self.env_kwargs = kwargs[0]
        self.combine = combine

    def bind(self, env):
        for m in self.members:
            m.bind(env)
        return self

    def reset(self) -> None:
        for m in self.members:
            m.reset()

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        acts = np.stack([m.predict(obs, None, episode_start, True)[0] for m in self.members])
        return (np.median if self.combine == "median" else np.mean)(acts, axis=0), None


def factory(spec: str):
    """``ens-mean:a,b,c`` / ``ens-median:a,b,c``, else the harness's resolver."""
    if spec.startswith("ens-"):
        combine, _, members = spec[len("ens-") :].partition(":")
        return ClippedEnsemble(members.split(","), combine)
    from pneumo_env.policies import make_policy

    return make_policy(spec)


def main(argv: list[str] | None = None) -> int:
    from pneumo_env.benchmark import family_names
    from pneumo_env.evaluation.suite import run_jobs, suite_jobs, write_rows

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--members", nargs="+", required=True, help="agent run folders or names")
    p.add_argument("--combine", nargs="+", choices=COMBINES, default=list(COMBINES))
    p.add_argument("--plants", nargs="+", default=["nominal", "default", "harsh"])
    p.add_argument("--seeds", nargs="+", type=int, default=[9000, 9001, 9002])
    p.add_argument("--steps", type=int, default=3000)
    p.add_argument("--out", required=True, type=Path, help="folder for rows.csv and run.json")
    args = p.parse_args(argv)
    names = [f"ens-{c}:{','.join(args.members)}" for c in args.combine]
    jobs = suite_jobs(names, family_names(), args.plants, args.seeds, steps=args.steps)
    rows = run_jobs(jobs, factory, workers=1)
    write_rows(rows, args.out / "rows.csv")
    command = " ".join(["python scripts/ensemble_actions.py", *(argv or sys.argv[1:])])
    record = {"command": command, "policies": names, "plants": args.plants,
              "seeds": args.seeds, "steps": args.steps}  # fmt: skip
    (args.out / "run.json").write_text(json.dumps(record, indent=1) + "\n")
    for name in names:
        mine = [r for r in rows if r["policy"] == name]
        err = np.mean([float(r["mean_abs_error_pct"]) for r in mine])
        ops = np.mean([float(r["openings_per_min"]) for r in mine])
        print(f"{name.partition(':')[0]} of {len(args.members)}: {err:.3f} / {ops:.0f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
