"""Plant speed benchmark: PWM periods per second for one plant on one core.

Not a test (no test may depend on wall-clock speed). Run with ``make bench`` or
``python benchmarks/bench_plant.py``; the figures in the README come from it. Times are
process CPU time (``time.process_time``), best of ``--repeats``, so that other load on a
shared machine inflates them less than wall time would.

Workloads, all at the default solver settings, starting from rest:
* random: the harsh random duty sequence of the accuracy tests (both valves,
  holds of 1-7 periods; both valves at once 15 % of the time);
* tracking: a proportional controller (K = 3, thesis 6.3.4) tracking random
  steps held 2-10 s, the shape of a driving case (mostly quiet between steps),
  over 90,000 periods = the thesis's 1800 s driving case;
* idle: zero duty (both valves shut, piston held): the exact quiet path.
Also the reference solution (1 µs fixed RK4) on the random workload, for the
speed ratio, and the cost of calling ``Plant.step`` from Python.
"""

import argparse
import time

import numpy as np
from numba import njit

from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import N_TRACE_COLS, step_period
from pneumo_env.physics.reference_solver import random_duty_sequence, reference_period
from pneumo_env.plant import Plant, rest_state


@njit(cache=True)
def run_open_loop(y, p, duties):
    trace = np.empty((0, N_TRACE_COLS))
    ntrace = np.zeros(1, dtype=np.int64)
    counts = np.zeros(2, dtype=np.int64)
    steps = 0
    for k in range(duties.shape[0]):
        steps += step_period(y, p, duties[k, 0], duties[k, 1], counts, trace, ntrace)
    return steps


@njit(cache=True)
def run_p_control(y, p, reference, gain):
    trace = np.empty((0, N_TRACE_COLS))
    ntrace = np.zeros(1, dtype=np.int64)
    counts = np.zeros(2, dtype=np.int64)
    stroke = p[L.PC_X_CYL_MAX]
    steps = 0
    for k in range(reference.shape[0]):
        u = gain * (reference[k] - y[L.X_CYL] / stroke)  # (6.4) with the P part only
        u = min(max(u, -1.0), 1.0)
        steps += step_period(y, p, max(u, 0.0), max(-u, 0.0), counts, trace, ntrace)  # (6.1)-(6.2)
    return steps, counts[0], counts[1]


def step_reference(rng, n):
    ref = np.empty(n)
    k = 0
    while k < n:
        hold = int(rng.integers(100, 500))
        ref[k : k + hold] = 0.0 if rng.random() < 0.3 else rng.uniform(0.05, 0.95)
        k += hold
    return ref


def best_of(fn, repeats):
    best = np.inf
    out = None
    for _ in range(repeats):
        t0 = time.process_time()
        out = fn()
        best = min(best, time.process_time() - t0)
    return best, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--periods", type=int, default=20_000, help="periods of the random workload")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    params = PlantParams()
    p = params.to_array()
    rng = np.random.default_rng(args.seed)
    duties = random_duty_sequence(rng, args.periods)
    ref = step_reference(rng, 90_000)
    # warm-up (compile or load the cache)
    run_open_loop(rest_state(params), p, duties[:10])
    run_p_control(rest_state(params), p, ref[:10], 3.0)

    t_rand, sub = best_of(lambda: run_open_loop(rest_state(params), p, duties), args.repeats)
    t_track, (sub_t, n_sup, n_exh) = best_of(
        lambda: run_p_control(rest_state(params), p, ref, 3.0), args.repeats
    )
    idle = np.zeros((args.periods, 2))
    t_idle, _ = best_of(lambda: run_open_loop(rest_state(params), p, idle), args.repeats)

    n_ref = 200
    y = rest_state(params)
    c = np.zeros(2, dtype=np.int64)
    reference_period(y, p, 0.0, 0.0, 1e-6, c)
    t0 = time.process_time()
    for ds, de in duties[:n_ref]:
        reference_period(y, p, ds, de, 1e-6, c)
    t_ref = (time.process_time() - t0) / n_ref

    def run_plant(seq):
        plant = Plant(params)
        for ds, de in seq:
            plant.step(ds, de)

    n_py = 2000
    t_py, _ = best_of(lambda: run_plant(duties[:n_py]), args.repeats)
    t_py /= n_py
    t_py_idle, _ = best_of(lambda: run_plant(idle[:n_py]), args.repeats)
    t_py_idle /= n_py

    per_rand = t_rand / args.periods
    print(f"# pneumo-env plant benchmark (one core, default solver {params.solver})")
    print("| workload | periods/s | µs/period | substeps/period |")
    print("|---|---|---|---|")
    print(
        f"| random duties ({args.periods} periods) | {1 / per_rand:,.0f} | "
        f"{per_rand * 1e6:.1f} | {sub / args.periods:.1f} |"
    )
    print(
        f"| P-control on steps, 90,000 periods (1800 s) | {90_000 / t_track:,.0f} | "
        f"{t_track / 90_000 * 1e6:.1f} | {sub_t / 90_000:.1f} |"
    )
    print(
        f"| idle (valves shut, piston held) | {args.periods / t_idle:,.0f} | "
        f"{t_idle / args.periods * 1e6:.2f} | 1.0 |"
    )
    print(
        f"| reference, 1 µs RK4, random duties | {1 / t_ref:,.0f} | {t_ref * 1e6:.0f} | "
        f"{params.period_s / 1e-6:.0f} |"
    )
    print(f"| `Plant.step` from Python, random duties | {1 / t_py:,.0f} | {t_py * 1e6:.1f} | |")
    print(
        f"| `Plant.step` from Python, idle (call overhead) | {1 / t_py_idle:,.0f} | "
        f"{t_py_idle * 1e6:.2f} | |"
    )
    print()
    print(f"1800 s driving-type case: {t_track:.2f} s CPU ({n_sup} + {n_exh} openings)")
    print(f"speed ratio fast / reference on random duties: {t_ref / per_rand:,.0f}x")


if __name__ == "__main__":
    main()
