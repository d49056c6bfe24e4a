"""Loading a large bench log: time and peak memory of ``calibration.logs.load_log``.

Usage: ``python benchmarks/bench_log_load.py [--rows 1500000] [--repeats 3]``

Writes a synthetic bench-log CSV of ``--rows`` PWM periods (time, two duties, position,
pressure: about 50 MB for 1.5 M rows) to a temporary folder, then loads it in a fresh
interpreter per run and reports the CPU time of the load and the growth of the peak
resident memory (``ru_maxrss``) over the interpreter after its imports; best of
``--repeats``. ``--old`` also runs the previous row-by-row ``csv`` reader on the same file.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

CHILD = """
import csv, math, resource, sys, time
import numpy as np
from pneumo_env.calibration import logs
path, old = sys.argv[1], sys.argv[2] == "1"

def old_read(path):
    with open(path, newline="") as fh:
        reader = csv.reader(fh)
        header = [h.strip() for h in next(reader)]
        rows = [[float(s) if s.strip() else math.nan for s in row] for row in reader if row]
    return header, np.array(rows, dtype=float)

if old:
    logs._read_csv = old_read
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
t0 = time.process_time()
log = logs.load_log(path, 0.02, 0.03)
cpu = time.process_time() - t0
after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
print(len(log), cpu, (after - before) / 1024)
"""


def write_log(path: Path, rows: int) -> None:
    rng = np.random.default_rng(0)
    t = np.arange(rows) * 0.02
    data = np.column_stack(
        [t, rng.uniform(0, 1, rows), rng.uniform(0, 1, rows), rng.uniform(0, 0.03, rows),
         rng.uniform(1e5, 8e5, rows)]
    )  # fmt: skip
    header = "time_s,duty_supply,duty_exhaust,position_m,pressure_pa"
    np.savetxt(path, data, delimiter=",", fmt="%.9g", header=header, comments="")


def run(path: Path, old: bool) -> tuple[int, float, float]:
    out = subprocess.run(
        [sys.executable, "-c", CHILD, str(path), "1" if old else "0"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    return int(out[0]), float(out[1]), float(out[2])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rows", type=int, default=1_500_000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--old", action="store_true", help="also time the previous reader")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "big.csv"
        write_log(path, args.rows)
        size = path.stat().st_size / 1e6
        for label, old in (("load_log", False), ("previous reader", True)):
            if old and not args.old:
                continue
            results = [run(path, old) for _ in range(args.repeats)]
            n, cpu, mem = min(results, key=lambda r: r[1])
            print(f"{label:16s} {n} rows, {size:.0f} MB: {cpu:.2f} s CPU, "
                  f"peak memory +{min(r[2] for r in results):.0f} MB")  # fmt: skip


if __name__ == "__main__":
    main()
