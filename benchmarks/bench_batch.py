"""Batch plant speed: one plant, the serial batch and the threaded batch, N plants.

Not a test (no test may depend on wall-clock speed). Run with
``python benchmarks/bench_batch.py`` (options: ``--plants``, ``--threads``, ...); it prints a
Markdown table. Every row advances the same plants with the same duties, and the script
checks that all rows end in the same states, bit for bit.

Workloads (as in ``bench_plant.py``), each plant with its own seeded draws, from rest:
* random: the harsh random duty sequence of the accuracy tests;
* P-control: a proportional controller (K = 3, thesis 6.3.4) tracking random steps
  held 2-10 s (mostly quiet between steps); the duties are computed in numpy between
  batch calls, as the vector env does, and that time is included.

Rows:
* ``step_period``: one plant at a time in a numba loop (the single env's kernel);
* ``refcounted``: the same period code called without borrowed views, i.e. with numba's
  atomic reference counting at every call inside the period, as before the workspace
  change (pneumo_env/physics/borrow.py explains it);
* ``serial batch``: ``step_batch_serial`` over N plants;
* ``threaded batch``: ``step_batch_parallel`` with 1, 2, ... threads.

Times are wall-clock (best of ``--repeats``) per plant-period, and CPU time (all threads)
per plant-period; the speed-up is against the serial batch on the same workload.
``--busy K`` runs K CPU-bound processes beside the measurement, as on a shared machine.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time

import numba
import numpy as np
from numba import njit

from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.physics.batch import step_batch_parallel, step_batch_serial
from pneumo_env.physics.integrator import N_TRACE_COLS, _step_period, new_workspace, step_period
from pneumo_env.physics.reference_solver import random_duty_sequence
from pneumo_env.plant import rest_state


@njit(cache=True)
def _plants_one_by_one(ys, ps, duties, counts, refcounted, substeps):
    """Each plant alone over all periods (duties: periods × plants × 2); the substeps of
    every plant-period in ``substeps`` (periods × plants)."""
    trace = np.empty((0, N_TRACE_COLS))
    ntrace = np.zeros(1, dtype=np.int64)
    work, modes = new_workspace()
    for n in range(ys.shape[0]):
        y = ys[n].copy()  # its own array, as the single env's state
        p = ps[n].copy()
        c = np.zeros(2, dtype=np.int64)
        for k in range(duties.shape[0]):
            ds, de = duties[k, n, 0], duties[k, n, 1]
            if refcounted:
                substeps[k, n] = _step_period(y, p, ds, de, c, trace, ntrace, work, modes)
            else:
                substeps[k, n] = step_period(y, p, ds, de, c, trace, ntrace)
        ys[n] = y
        counts[n] = c


@njit(cache=True)
def _p_one_by_one(ys, ps, reference, gain, counts, refcounted, substeps):
    """Each plant alone under the P-controller (reference: periods × plants)."""
    trace = np.empty((0, N_TRACE_COLS))
    ntrace = np.zeros(1, dtype=np.int64)
    work, modes = new_workspace()
    for n in range(ys.shape[0]):
        y = ys[n].copy()
        p = ps[n].copy()
        c = np.zeros(2, dtype=np.int64)
        stroke = p[L.PC_X_CYL_MAX]
        for k in range(reference.shape[0]):
            u = gain * (reference[k, n] - y[L.X_CYL] / stroke)  # (6.4), P part only
            u = min(max(u, -1.0), 1.0)
            ds, de = max(u, 0.0), max(-u, 0.0)  # (6.1)-(6.2)
            if refcounted:
                substeps[k, n] = _step_period(y, p, ds, de, c, trace, ntrace, work, modes)
            else:
                substeps[k, n] = step_period(y, p, ds, de, c, trace, ntrace)
        ys[n] = y
        counts[n] = c


@njit(cache=True)
def _refcounted_batch(ys, ps, duties, counts):
    """The serial batch with atomic reference counting (the pre-change cost)."""
    trace = np.empty((0, N_TRACE_COLS))
    ntrace = np.zeros(1, dtype=np.int64)
    work, modes = new_workspace()
    for n in range(ys.shape[0]):
        counts[n, 0] = 0
        counts[n, 1] = 0
        _step_period(
            ys[n], ps[n], duties[n, 0], duties[n, 1], counts[n], trace, ntrace, work, modes
        )


def step_reference(rng: np.random.Generator, n: int) -> np.ndarray:
    """Random steps held 100-500 periods, 30 % of them at 0 (bench_plant.py's reference)."""
    ref = np.empty(n)
    k = 0
    while k < n:
        hold = int(rng.integers(100, 500))
        ref[k : k + hold] = 0.0 if rng.random() < 0.3 else rng.uniform(0.05, 0.95)
        k += hold
    return ref


def batch_runner(kernel, workload, ys0, ps, gain=3.0):
    """A function that runs ``kernel(ys, ps, duties, counts)`` over the workload; returns ys."""
    stroke = ps[:, L.PC_X_CYL_MAX]

    def run():
        ys = ys0.copy()
        counts = np.zeros((ys.shape[0], 2), dtype=np.int64)
        total = np.zeros_like(counts)
        if workload["kind"] == "random":
            for duties in workload["duties"]:
                kernel(ys, ps, duties, counts)
                total += counts
        else:
            duties = np.zeros((ys.shape[0], 2))
            for ref in workload["reference"]:
                u = np.clip(gain * (ref - ys[:, L.X_CYL] / stroke), -1.0, 1.0)
                duties[:, 0] = np.maximum(u, 0.0)
                duties[:, 1] = np.maximum(-u, 0.0)
                kernel(ys, ps, duties, counts)
                total += counts
        return ys, total

    return run


def one_by_one_runner(workload, ys0, ps, refcounted, gain=3.0):
    def run():
        ys = ys0.copy()
        counts = np.zeros((ys.shape[0], 2), dtype=np.int64)
        if workload["kind"] == "random":
            substeps = np.zeros(workload["duties"].shape[:2], dtype=np.int64)
            _plants_one_by_one(ys, ps, workload["duties"], counts, refcounted, substeps)
        else:
            substeps = np.zeros(workload["reference"].shape, dtype=np.int64)
            _p_one_by_one(ys, ps, workload["reference"], gain, counts, refcounted, substeps)
        return ys, counts, substeps

    return run


BALANCE_THREADS = (2, 4, 8, 16)


def static_split_speedup(cost: np.ndarray, n_plants: int) -> dict[int, float]:
    """Speed-up bound of T threads over one when each call waits for the slowest chunk.

    Args:
        cost: (periods, plants) cost of every plant-period.
        n_plants: plants per call.

    Returns:
        {T: total cost / sum over periods of the costliest chunk's cost}.
    """
    out = {}
    for t in BALANCE_THREADS:
        if t > n_plants:
            continue
        edges = np.linspace(0, n_plants, t + 1).round().astype(int)
        chunks = np.stack(
            [cost[:, a:b].sum(axis=1) for a, b in zip(edges[:-1], edges[1:], strict=True)]
        )
        out[t] = cost.sum() / chunks.max(axis=0).sum()
    return out


def measure(run, repeats):
    """Best wall time and its CPU time over ``repeats`` runs, and the last result."""
    best = (np.inf, np.inf)
    out = None
    for _ in range(repeats):
        w0, c0 = time.perf_counter(), time.process_time()
        out = run()
        w, c = time.perf_counter() - w0, time.process_time() - c0
        if w < best[0]:
            best = (w, c)
    return best, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plants", type=int, default=64)
    ap.add_argument("--periods", type=int, default=300, help="periods of the random workload")
    ap.add_argument("--p-periods", type=int, default=2000, help="periods of the P workload")
    ap.add_argument(
        "--threads",
        type=int,
        nargs="+",
        default=sorted({1, 2, numba.config.NUMBA_NUM_THREADS}),
        help="thread counts of the threaded batch",
    )
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument(
        "--busy",
        type=int,
        default=0,
        help="CPU-bound processes to run beside the measurement (a shared machine)",
    )
    args = ap.parse_args()
    hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(args.busy)]
    try:
        _bench(args)
    finally:
        for hog in hogs:
            hog.kill()
            hog.wait()


def _bench(args: argparse.Namespace) -> None:

    params = PlantParams()
    n = args.plants
    ps = np.tile(params.to_array(), (n, 1))
    ys0 = np.tile(rest_state(params), (n, 1))
    rngs = [np.random.default_rng(s) for s in np.random.SeedSequence(args.seed).spawn(n)]
    workloads = {
        "random duties": {
            "kind": "random",
            "duties": np.stack([random_duty_sequence(r, args.periods) for r in rngs], axis=1),
        },
        "P-control on steps": {
            "kind": "p",
            "reference": np.stack([step_reference(r, args.p_periods) for r in rngs], axis=1),
        },
    }

    def serial(ys, ps, duties, counts):
        status = np.empty(ys.shape[0], dtype=np.int64)
        return step_batch_serial(ys, ps, duties, counts, np.ones(ys.shape[0], np.bool_), status)

    def refcounted(ys, ps, duties, counts):
        _refcounted_batch(ys, ps, duties, counts)

    def threaded(t):
        def kernel(ys, ps, duties, counts):
            active = np.ones(ys.shape[0], np.bool_)
            status = np.empty(ys.shape[0], dtype=np.int64)
            numba.set_num_threads(t)  # what step_batch_masked(threads=t) does
            return step_batch_parallel(ys, ps, duties, counts, active, status)

        return kernel

    load = os.getloadavg()[0]
    print(
        f"# pneumo-env batch benchmark: {n} plants, {os.cpu_count()} cores, "
        f"NUMBA_NUM_THREADS={numba.config.NUMBA_NUM_THREADS}, "
        f"threading layer {_layer()}, load average {load:.1f} at start, "
        f"{args.busy} busy processes beside"
    )
    print()
    print(
        "| workload | kernel | threads | plant-periods/s | µs/plant-period (wall) "
        "| CPU µs/plant-period | speed-up vs serial batch |"
    )
    print("|---|---|---|---|---|---|---|")
    balance = {}
    for name, wl in workloads.items():
        periods = len(wl["duties"] if wl["kind"] == "random" else wl["reference"])
        rows = [
            ("`step_period`, one plant at a time", 1, one_by_one_runner(wl, ys0, ps, False)),
            ("refcounted `step_period`, one at a time", 1, one_by_one_runner(wl, ys0, ps, True)),
            ("refcounted serial batch", 1, batch_runner(refcounted, wl, ys0, ps)),
            ("serial batch", 1, batch_runner(serial, wl, ys0, ps)),
        ]
        rows += [
            ("threaded batch", t, batch_runner(threaded(t), wl, ys0, ps)) for t in args.threads
        ]
        for _, _, run in rows:  # compile or load the cache, outside the timing
            _warm(run, wl)
        results = [(label, t, *measure(run, args.repeats)) for label, t, run in rows]
        ref_ys = results[3][3][0]
        ref_wall = results[3][2][0]
        balance[name] = static_split_speedup(results[0][3][2].astype(float), n)
        for label, t, (wall, cpu), (ys, *_) in results:
            if not np.array_equal(ys, ref_ys):
                raise AssertionError(f"{label} ({t} threads) ended in other states")
            per = wall / (periods * n)
            print(
                f"| {name} | {label} | {t} | {1 / per:,.0f} | {per * 1e6:.1f} "
                f"| {cpu / (periods * n) * 1e6:.1f} | {ref_wall / wall:.2f} |"
            )
    print()
    print(f"load average {os.getloadavg()[0]:.1f} at the end (a shared machine inflates times)")
    print()
    print(
        f"Bound from load balance alone (cost of a plant-period taken as its substeps, the "
        f"{n} plants split into equal contiguous chunks per thread as numba's prange does):"
    )
    print()
    print("| workload | " + " | ".join(f"{t} threads" for t in BALANCE_THREADS) + " |")
    print("|---|" + "---|" * len(BALANCE_THREADS))
    for name, bound in balance.items():
        print(
            f"| {name} | "
            + " | ".join(f"{bound.get(t, float('nan')):.1f}×" for t in BALANCE_THREADS)
            + " |"
        )


def _warm(run, workload) -> None:
    key = "duties" if workload["kind"] == "random" else "reference"
    full = workload[key]
    workload[key] = full[:2]
    try:
        run()
    finally:
        workload[key] = full


def _layer() -> str:
    try:
        return numba.threading_layer()
    except ValueError:
        return "not started"


if __name__ == "__main__":
    main()
