"""Evaluation speed: the whole suite per policy, and 10 seeds of the 1800 s driving case.

Usage: ``python benchmarks/bench_suite.py [--policy pid] [--agent sac_randomized]
[--workers 2] [--full-suite] [--driving-case]``

* ``--full-suite``: one policy over every family × plant set × 10 TEST seeds
  (``pneumo_env.evaluation.suite``, 7.2 M PWM steps), wall time with ``--workers`` processes.
* ``--driving-case``: an SB3 agent on 10 seeds of the 1800 s driving case, (a) the old way —
  one ``gymnasium.make`` env per seed and SB3's ``predict`` per step
  (``pneumo_env.evaluation.runner.run_episode``) — and (b) the suite's way — the 10 seeds in
  one batched vector env, one call of the exported actor per step. Both wall times, and the
  ratio. The old way is timed on ``--old-seeds`` seeds and scaled to 10 (it is linear in the
  number of seeds); say so when quoting it.
"""

from __future__ import annotations

import argparse
import time


def full_suite(policy: str, workers: int) -> None:
    from pneumo_env.benchmark import family_names
    from pneumo_env.evaluation.suite import run_jobs, suite_jobs
    from pneumo_env.plant_sets import PLANT_SETS

    jobs = suite_jobs([policy], family_names(), list(PLANT_SETS))
    t0 = time.perf_counter()
    rows = run_jobs(jobs, workers=workers)
    wall = time.perf_counter() - t0
    steps = sum(r["steps"] for r in rows)
    cpu = sum(r["cpu_s_per_seed"] for r in rows)
    print(f"| {policy} | {len(rows)} | {steps:,} | {wall:.0f} | {cpu:.0f} | {workers} |")


def driving_case(agent: str, old_seeds: int) -> None:
    from agents.policy import load_agent
    from pneumo_env.evaluation.runner import run_episode
    from pneumo_env.evaluation.suite import Job, run_job

    policy = load_agent(agent)
    t0 = time.perf_counter()
    for seed in range(old_seeds):
        run_episode(policy, "PneumoDrivingCase-v1", seed=1000 + seed)
    old = (time.perf_counter() - t0) / old_seeds * 10
    from pneumo_env.references import driving_case_path

    ref = f"file:{driving_case_path()}"
    t0 = time.perf_counter()
    run_job(Job(f"agent:{agent}", ref, "nominal", tuple(range(1000, 1010)), steps=90_000))
    new = time.perf_counter() - t0
    print(f"| {agent} | {old:.0f} (from {old_seeds} seeds) | {new:.0f} | {old / new:.1f}x |")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--policy", nargs="+", default=["pid"])
    p.add_argument("--agent", default="sac_randomized")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--old-seeds", type=int, default=2)
    p.add_argument("--full-suite", action="store_true")
    p.add_argument("--driving-case", action="store_true")
    args = p.parse_args()
    if args.full_suite:
        print("| policy | episodes | PWM steps | wall [s] | CPU [s] | workers |")
        print("|---|---|---|---|---|---|")
        for policy in args.policy:
            full_suite(policy, args.workers)
    if args.driving_case:
        print("| agent | old: 10 seeds, per-step predict [s] | suite: batched [s] | speed-up |")
        print("|---|---|---|---|")
        driving_case(args.agent, args.old_seeds)


if __name__ == "__main__":
    main()
