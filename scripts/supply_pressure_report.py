"""The 8.2 bar supply of thesis 2.1 read as absolute (the nominal) or as gauge.

Prints the supply valve's opening-threshold and re-close-limit duties at the x = 0 and
full-stroke balance pressures, and the exhaust openings before the piston moves in the
fill-then-vent experiment of thesis 5.4, for P_sup = 8.2e5 Pa (absolute) and
P_sup = 8.2e5 + P_atm = 9.213e5 Pa (8.2 bar gauge):

    PYTHONPATH=. .venv/bin/python scripts/supply_pressure_report.py [--tol 0.0005]
"""

from __future__ import annotations

import argparse

from pneumo_env import analysis as A
from pneumo_env.params import PlantParams


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tol", type=float, default=0.0005, help="bisection width of the duties")
    args = ap.parse_args()
    nominal = PlantParams()
    gauge = nominal.replace(supply_pressure_pa=8.2e5 + nominal.atmospheric_pressure_pa)
    c = nominal.cylinder
    p_x0 = nominal.rest_pressure_pa
    p_full = nominal.atmospheric_pressure_pa + (
        c.spring_preload_n + c.spring_rate_n_per_m * c.stroke_m
    ) / (c.piston_area_m2)
    print(
        "| P_sup | opening duty, x = 0 | opening duty, full stroke | re-close limit, x = 0 | "
        "re-close limit, full stroke | exhaust openings before motion (5.4) |"
    )
    print("|---|---|---|---|---|---|")
    rows = {}
    for name, pp in (("8.2 bar absolute (nominal)", nominal), ("8.2 bar gauge", gauge)):
        op = [A.opening_duty(pp, "supply", p, tol=args.tol) for p in (p_x0, p_full)]
        rc = [A.reclose_limit_duty(pp, "supply", p, tol=args.tol) for p in (p_x0, p_full)]
        n = A.fill_then_vent(pp)["openings_before_motion"]
        rows[name] = op + rc
        print(
            f"| {name} ({pp.supply_pressure_pa:.4g} Pa) | {op[0]:.4f} | {op[1]:.4f} | "
            f"{rc[0]:.4f} | {rc[1]:.4f} | {n} |"
        )
    a, g = rows.values()
    print(
        "\nchange gauge − absolute [points]: "
        + ", ".join(f"{100 * (y - x):+.2f}" for x, y in zip(a, g, strict=True))
        + f"\n(pressures: x = 0 {p_x0:.5g} Pa, full stroke {p_full:.5g} Pa; "
        f"bisection to {args.tol})"
    )


if __name__ == "__main__":
    main()
