"""How a policy spends its openings: pulse rate, pulse sizes, sign flips, holds against moves.

For each policy (and, with ``--dead-zone``, the same policy with every action of magnitude
below a threshold set to 0), on the given families × plant sets × seeds:

* ``error`` and ``openings/min``: the suite's mean abs. error [% stroke] and openings per
  minute (the numbers of ``scripts/pareto_summary.py`` on the same episodes);
* ``pulses``: share of PWM periods with |signed duty| > 0.17, below the valves' lowest
  opening duty (≈ 0.195, ``tests/agents/test_imitate.py``), so a sub-threshold duty is not
  a pulse;
* ``flips``: share of pulses whose sign differs from the previous pulse's (fill after vent or
  vent after fill: a correction of an overshoot);
* ``open/min hold`` and ``open/min move``: openings per minute in the periods where the
  reference has been constant for the last 5 periods (a hold) and in the others.

Usage::

    python scripts/pulse_stats.py --policies oracle:configs/oracle/oracle_fine.yaml \\
        agent:v1_dagger_fine_ppo --families driving_smooth --plants default
    python scripts/pulse_stats.py --policies agent:runs/v1_dagger_h8_l1_feat300_fine_big \\
        --dead-zone 0.1 0.2          # the validation seeds, every family, 3 plant sets

Defaults: every family, plant sets ``nominal default harsh``, the validation seeds
9000-9002, 3000 periods (60 s), as the validation runs of ``docs/agents.md``.
"""

from __future__ import annotations

import argparse

import numpy as np

from pneumo_env.evaluation.metrics import static_mask

PULSE_DUTY = 0.17
"""|signed duty| above which a period counts as a pulse [-] (below the ≈0.195 opening duty)."""
HOLD_PERIODS = 5
"""A hold: the reference unchanged over the last this many periods."""


class DeadZone:
    """``policy`` with every action of magnitude below ``threshold`` set to 0."""

    def __init__(self, policy, threshold: float) -> None:
        self.policy, self.threshold = policy, float(threshold)
        self.env_kwargs = getattr(policy, "env_kwargs", {})

    def __getattr__(self, name):
        return getattr(self.policy, name)

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        action, state = self.policy.predict(obs, state, episode_start, deterministic)
        action = np.array(action, dtype=np.float32, copy=True)
        action[np.abs(action) < self.threshold] = 0.0
        return action, state


def factory(spec: str):
    """``dz<threshold>:<policy>`` → :class:`DeadZone`; anything else: the suite's resolver."""
    from pneumo_env.policies import make_policy

    if spec.startswith("dz"):
        threshold, _, rest = spec[2:].partition(":")
        return DeadZone(make_policy(rest), float(threshold))
    return make_policy(spec)


def episode_stats(tr) -> dict[str, np.ndarray]:
    """Per-seed sums of one job's traces (:class:`~pneumo_env.evaluation.suite.JobTraces`)."""
    ref, duty = tr.reference, tr.duty
    openings = tr.openings.sum(axis=2)
    hold = np.stack([static_mask(ref[:, i], HOLD_PERIODS) for i in range(ref.shape[1])], axis=1)
    pulse = np.abs(duty) > PULSE_DUTY
    flips = np.zeros(ref.shape[1])
    for i in range(ref.shape[1]):
        s = np.sign(duty[pulse[:, i], i])
        flips[i] = np.sum(s[1:] != s[:-1])
    return {
        "periods": np.full(ref.shape[1], float(len(ref))),
        "pulses": pulse.sum(axis=0).astype(float),
        "flips": flips,
        "hold_periods": hold.sum(axis=0).astype(float),
        "hold_openings": (openings * hold).sum(axis=0).astype(float),
        "move_openings": (openings * ~hold).sum(axis=0).astype(float),
    }


def main() -> None:
    from pneumo_env.benchmark import family_names
    from pneumo_env.evaluation.metrics import trajectory_metrics
    from pneumo_env.evaluation.suite import Job, job_traces

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--policies", nargs="+", required=True)
    p.add_argument("--families", nargs="+", default=None, help="default: every family")
    p.add_argument("--plants", nargs="+", default=["nominal", "default", "harsh"])
    p.add_argument("--seeds", nargs="+", type=int, default=[9000, 9001, 9002])
    p.add_argument("--steps", type=int, default=3000)
    p.add_argument("--dead-zone", nargs="*", type=float, default=[],
                   help="also each policy with |action| < each value set to 0")  # fmt: skip
    args = p.parse_args()
    for d in args.dead_zone:
        if not 0.0 < d < 1.0:
            p.error(f"--dead-zone {d}: must be in (0, 1)")
    families = args.families or list(family_names())
    specs = [s for pol in args.policies for s in [pol, *(f"dz{d}:{pol}" for d in args.dead_zone)]]
    print("| policy | error [% stroke] | openings/min | pulses | flips | open/min hold | "
          "open/min move |")  # fmt: skip
    print("|---|---|---|---|---|---|---|")
    period_s = None
    for spec in specs:
        errs, opens, tot = [], [], {}
        for fam in families:
            for plant in args.plants:
                job = Job(spec, fam, plant, tuple(args.seeds), args.steps)
                tr = job_traces(job, factory, threads=1)
                period_s = float(tr.time_s[0])
                for i in range(len(args.seeds)):
                    m = trajectory_metrics(tr.time_s, tr.reference[:, i], tr.position[:, i],
                                           tr.duty[:, i], tr.openings[:, i])  # fmt: skip
                    errs.append(m["mean_abs_error_pct"])
                    opens.append(m["openings_per_min"])
                for k, v in episode_stats(tr).items():
                    tot[k] = tot.get(k, 0.0) + float(v.sum())
        per_min = 60.0 / period_s
        hold_min = tot["hold_periods"] / per_min
        move_min = (tot["periods"] - tot["hold_periods"]) / per_min
        hold = f"{tot['hold_openings'] / hold_min:.0f}" if hold_min > 0 else "—"
        pulses = tot["pulses"] / tot["periods"]
        flips = tot["flips"] / max(tot["pulses"], 1.0)
        move = tot["move_openings"] / move_min
        cells = [f"{np.mean(errs):.3f}", f"{np.mean(opens):.0f}", f"{pulses:.3f}", f"{flips:.2f}",
                 hold, f"{move:.0f}"]  # fmt: skip
        print(f"| {spec} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    main()
