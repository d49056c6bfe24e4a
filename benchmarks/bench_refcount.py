"""Why a period costs what it costs: numba's atomic reference counting, measured.

Not a test. Run with ``python benchmarks/bench_refcount.py``; it prints a Markdown table
of CPU time per plant-period for one code path (the serial batch over N plants on random
duties) with one thing changed at a time:

* where the workspace comes from (allocated each period, as ``step_period`` did, or
  preallocated once);
* which arrays are passed into the period as *borrowed* views (no MemInfo, so numba's
  NRT skips their reference counts; pneumo_env/physics/borrow.py): none (the code before
  this change), the caller's arrays (y, p, counts, trace: what a ``prange`` gufunc body
  gets, the reason the ``prange`` build was faster on one thread), the workspace only,
  or all of them (today's ``step_period_ws``);
* and, in a subprocess compiled afresh, the unchanged code with numba's own switch
  ``numba.core.runtime.nrtdynmod._disable_atomicity = 1`` (the same reference counts,
  done with plain instead of atomic increments), and with ``NUMBA_DEBUG_NRT=1`` to count
  the reference-count operations a period does on arrays that have a MemInfo.

All variants end in the same states bit for bit (checked). Pin it to one core for steadier
figures: ``taskset -c 1 python benchmarks/bench_refcount.py``.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from numba import njit

from pneumo_env.params import PlantParams
from pneumo_env.physics.borrow import borrowed
from pneumo_env.physics.integrator import N_TRACE_COLS, _step_period, new_workspace
from pneumo_env.physics.reference_solver import random_duty_sequence
from pneumo_env.plant import rest_state

# variant -> (preallocated workspace, borrow caller's arrays, borrow workspace)
VARIANTS = {
    "workspace allocated per period, nothing borrowed (before)": (False, False, False),
    "workspace preallocated, nothing borrowed": (True, False, False),
    "allocated, caller's arrays borrowed (as a prange body)": (False, True, False),
    "allocated, workspace borrowed": (False, False, True),
    "preallocated, all borrowed (step_period_ws, now)": (True, True, True),
    "allocated per period, all borrowed (step_period, now)": (False, True, True),
}


@njit(cache=True, error_model="numpy")
def _period(y, p, ds, de, c, trace, ntrace, work, modes, borrow_args, borrow_work):
    if borrow_args and borrow_work:
        return _step_period(
            borrowed(y),
            borrowed(p),
            ds,
            de,
            borrowed(c),
            borrowed(trace),
            borrowed(ntrace),
            borrowed(work),
            borrowed(modes),
        )
    if borrow_args:
        return _step_period(
            borrowed(y),
            borrowed(p),
            ds,
            de,
            borrowed(c),
            borrowed(trace),
            borrowed(ntrace),
            work,
            modes,
        )
    if borrow_work:
        return _step_period(y, p, ds, de, c, trace, ntrace, borrowed(work), borrowed(modes))
    return _step_period(y, p, ds, de, c, trace, ntrace, work, modes)


@njit(cache=True, error_model="numpy")
def _batch(ys, ps, duties, counts, prealloc, borrow_args, borrow_work):
    trace = np.empty((0, N_TRACE_COLS))
    ntrace = np.zeros(1, dtype=np.int64)
    shared_work, shared_modes = new_workspace()
    for n in range(ys.shape[0]):
        counts[n, 0] = 0
        counts[n, 1] = 0
        if prealloc:
            work, modes = shared_work, shared_modes
        else:
            work, modes = new_workspace()
        _period(
            ys[n],
            ps[n],
            duties[n, 0],
            duties[n, 1],
            counts[n],
            trace,
            ntrace,
            work,
            modes,
            borrow_args,
            borrow_work,
        )
        work[0, 0] = 0.0  # the owner outlives the borrowed views


def _workload(plants: int, periods: int, seed: int):
    params = PlantParams()
    rngs = [np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(plants)]
    duties = np.stack([random_duty_sequence(r, periods) for r in rngs], axis=1)
    ys0 = np.tile(rest_state(params), (plants, 1))
    ps = np.tile(params.to_array(), (plants, 1))
    return ys0, ps, duties


def _run(flags, ys0, ps, duties):
    ys = ys0.copy()
    counts = np.zeros((ys.shape[0], 2), np.int64)
    t0 = time.process_time()
    for d in duties:
        _batch(ys, ps, d, counts, *flags)
    return time.process_time() - t0, ys


_CHILD = """
import sys
import numpy as np
if sys.argv[1] == "nonatomic":
    import numba.core.runtime.nrtdynmod as nrtdynmod
    nrtdynmod._disable_atomicity = 1
sys.path.insert(0, sys.argv[4])
from bench_refcount import VARIANTS, _workload, _run
ys0, ps, duties = _workload(int(sys.argv[2]), int(sys.argv[3]), 0)
before, now = list(VARIANTS.values())[0], list(VARIANTS.values())[4]
if sys.argv[1] == "count":  # one run: NUMBA_DEBUG_NRT prints its refcount operations
    _run(before, ys0, ps, duties)
    sys.exit(0)
_run(before, ys0, ps, duties[:2])
_run(now, ys0, ps, duties[:2])
t_before, t_now = [], []
for _ in range(int(sys.argv[5])):
    t_before.append(_run(before, ys0, ps, duties)[0])
    t_now.append(_run(now, ys0, ps, duties)[0])
print(min(t_before), min(t_now), _run(before, ys0, ps, duties)[1].sum())
"""


def _child(mode: str, plants: int, periods: int, repeats: int, env_extra: dict) -> str:
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache, **env_extra)
        here = os.path.dirname(os.path.abspath(__file__))
        args = [sys.executable, "-c", _CHILD, mode, str(plants), str(periods), here, str(repeats)]
        out = subprocess.run(args, env=env, capture_output=True, text=True, check=True)
    return out.stdout


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plants", type=int, default=64)
    ap.add_argument("--periods", type=int, default=40)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--count-periods", type=int, default=100)
    ap.add_argument(
        "--only",
        type=int,
        choices=range(len(VARIANTS)),
        help="run variant i (0-based, table order) once over --periods, untimed, and exit: "
        "for `valgrind --tool=callgrind` (subtract a --periods 1 run for start-up)",
    )
    args = ap.parse_args()
    ys0, ps, duties = _workload(args.plants, args.periods, 0)
    n = args.plants * args.periods
    if args.only is not None:
        flags = list(VARIANTS.values())[args.only]
        _run(flags, ys0, ps, duties[:1])  # compile or load the cache
        print(
            f"{list(VARIANTS)[args.only]}: sum of states {_run(flags, ys0, ps, duties)[1].sum()!r}"
        )
        return
    for flags in VARIANTS.values():
        _run(flags, ys0, ps, duties[:2])  # compile or load the cache
    reference = _run(next(iter(VARIANTS.values())), ys0, ps, duties)[1]
    times = {name: [] for name in VARIANTS}
    for _ in range(args.repeats):  # interleaved, so that load changes hit every variant
        for name, flags in VARIANTS.items():
            t, ys = _run(flags, ys0, ps, duties)
            if not np.array_equal(ys, reference):
                raise AssertionError(f"{name}: other states")
            times[name].append(t / n * 1e6)
    print(f"# numba reference counting: {args.plants} plants × {args.periods} periods")
    print("| variant | CPU µs/plant-period (min) | median |")
    print("|---|---|---|")
    for name, v in times.items():
        print(f"| {name} | {min(v):.1f} | {np.median(v):.1f} |")
    print()
    print("Fresh compile in a subprocess, refcounts atomic (numba's default) or plain:")
    print()
    print("| refcount increments | before (nothing borrowed) | now (all borrowed) |")
    print("|---|---|---|")
    for mode in ("atomic", "nonatomic"):
        before, now, total = _child(mode, args.plants, args.periods, args.repeats, {}).split()
        if float(total) != reference.sum():
            raise AssertionError(f"{mode} child: other states")
        label = "atomic (default)" if mode == "atomic" else "plain (`_disable_atomicity = 1`)"
        print(f"| {label} | {float(before) / n * 1e6:.1f} | {float(now) / n * 1e6:.1f} |")
    # Count the reference-count operations on owned arrays: NUMBA_DEBUG_NRT prints one
    # line per incref/decref on a non-NULL MemInfo.
    count = {}
    for periods in (1, 1 + args.count_periods):
        out = _child("count", 1, periods, 1, {"NUMBA_DEBUG_NRT": "1"})
        count[periods] = out.count("NRT_Incref") + out.count("NRT_Decref")
    per_period = (count[1 + args.count_periods] - count[1]) / args.count_periods
    print()
    print(
        f"Before this change a period did {per_period:,.0f} atomic refcount operations "
        f"(NUMBA_DEBUG_NRT=1, one plant, random duties, periods 2-{1 + args.count_periods})"
    )


if __name__ == "__main__":
    main()
