"""Wall time of evaluating one classic policy on the full 1800 s driving case.

Target (issue "Thesis controllers and evaluation"): < 15 s per classic policy.

    python benchmarks/bench_evaluation.py [--policies pid fuzzy_i p_feedforward] [--duration 1800]

The machine is shared: CPU time of this process is printed beside wall time.
Also reports the oracle's cost per PWM period on a short stretch.
"""

from __future__ import annotations

import argparse
import time

from baselines import make_policy
from pneumo_env.evaluation.metrics import mean_relative_error
from pneumo_env.evaluation.runner import run_episode

TARGET_S = 15.0


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--policies", nargs="+", default=["pid", "fuzzy_i", "p_feedforward"])
    p.add_argument("--duration", type=float, default=1800.0)
    p.add_argument("--oracle-periods", type=int, default=500)
    args = p.parse_args(argv)
    n = round(args.duration / 0.02)
    run_episode(make_policy("p_feedforward"), n_steps=50)  # compile / warm caches
    worst = 0.0
    for name in args.policies:
        policy = make_policy(name)
        t0, c0 = time.perf_counter(), time.process_time()
        tr = run_episode(policy, n_steps=n)
        total, cpu = time.perf_counter() - t0, time.process_time() - c0
        worst = max(worst, total)
        mre = 100 * mean_relative_error(tr.reference[1:], tr.position[1:])
        print(
            f"{name:24s} {args.duration:6.0f} s cycle: {total:6.2f} s wall, {cpu:6.2f} s CPU "
            f"({1e6 * tr.wall_time_s / n:5.1f} us/period loop), mean rel. error {mre:.3f} %"
        )
    if args.oracle_periods:
        oracle = make_policy("oracle")
        run_episode(oracle, n_steps=5)
        c0 = time.process_time()
        tr = run_episode(oracle, n_steps=args.oracle_periods)
        cpu = time.process_time() - c0
        print(
            f"{'oracle':24s} {1e3 * tr.wall_time_s / args.oracle_periods:.2f} ms wall, "
            f"{1e3 * cpu / args.oracle_periods:.2f} ms CPU per period"
        )
    status = "OK" if worst < TARGET_S else "SLOW"
    print(f"slowest classic policy: {worst:.2f} s (target < {TARGET_S:g} s) {status}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
