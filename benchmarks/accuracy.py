"""Fast integrator vs the 1 µs reference: per-state maximum error over random duty sequences.

Usage: ``python benchmarks/accuracy.py [--seeds 5] [--periods 400]``. Prints a Markdown table
(error as a fraction of each state's range, see ``reference_solver.state_ranges``) for the README.
"""

import argparse
import dataclasses

import numpy as np

from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.physics.reference_solver import compare_to_reference, random_duty_sequence


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--periods", type=int, default=400)
    args = ap.parse_args()
    nominal = PlantParams()
    hot_diode = dataclasses.replace(nominal.supply, off_phase="diode", coil_temperature_k=380.0)
    ec = dataclasses.replace(nominal.supply, coil_model="energy_consistent")
    cases = {
        "nominal (clamp, 300 K)": nominal,
        "diode, 380 K": nominal.replace(supply=hot_diode, exhaust=hot_diode),
        "thermal model": nominal.replace(thermal_model=True),
        "energy-consistent coil": nominal.replace(supply=ec, exhaust=ec),
    }
    print("| case | max error (state) | openings fast = reference | fast µs/period | ref/fast |")
    print("|---|---|---|---|---|")
    for name, params in cases.items():
        worst, arg, same, t_fast, t_ref, n = 0.0, "", True, 0.0, 0.0, 0
        for seed in range(args.seeds):
            duties = random_duty_sequence(np.random.default_rng(seed), args.periods)
            r = compare_to_reference(params.to_array(), duties)
            e = r["error"][: L.ARMED_SUP]
            if e.max() > worst:
                worst, arg = float(e.max()), L.STATE_NAMES[int(e.argmax())]
            same &= bool(np.array_equal(r["openings_fast"], r["openings_ref"]))
            t_fast += r["seconds_fast"]
            t_ref += r["seconds_ref"]
            n += args.periods
        print(
            f"| {name} | {worst:.1e} ({arg}) | {same} | {t_fast / n * 1e6:.0f} | "
            f"{t_ref / t_fast:.0f} |"
        )
    print(f"\n{args.seeds} seeds x {args.periods} periods per case, seeds 0..{args.seeds - 1}")


if __name__ == "__main__":
    main()
