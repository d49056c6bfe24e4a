"""What the energy-consistent coil changes: inductance, opening thresholds, flight current, energy.

Compares ``coil_model="thesis"`` (the nominal plant, (2.7)-(2.8)) with
``coil_model="energy_consistent"`` (L = L_leak + μ0·N²·A_p/(x_0 − x), full (2.6), force
½·i²·dL/dx = (2.13)), both with today's N, A_p, x_0, and with a what-if refit of the
energy-consistent coil (N and x_0 chosen so that L(0) = L_0 = 0.46 H and the seated
force at a given current are those of the thesis coil). Prints Markdown tables:

    PYTHONPATH=. .venv/bin/python scripts/coil_model_report.py

Figures: opening-threshold and re-close-limit duties (``analysis.opening_duty``,
``analysis.reclose_limit_duty``, bisection to 0.25 %) at the x = 0 and full-stroke
balance pressures; the coil current while the plunger flies
(duty 0.5, pressure held fixed); the energy audit of one period (``physics/energy.py``).
"""

from __future__ import annotations

import argparse
import dataclasses
import math

import numpy as np

from pneumo_env import analysis as A
from pneumo_env.analysis import fixed_pressure_plant
from pneumo_env.params import MU_0, PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.physics.energy import audit_period, magnetic_energy
from pneumo_env.plant import rest_state


def with_coil(params: PlantParams, **changes) -> PlantParams:
    return params.replace(
        supply=dataclasses.replace(params.supply, **changes),
        exhaust=dataclasses.replace(params.exhaust, **changes),
    )


def refit(params: PlantParams) -> PlantParams:
    """Energy-consistent coil with L(0) = L_0 and the thesis's seated force constant K/x_0²."""
    v = params.supply
    k = v.magnetic_constant
    x0 = v.inductance_h * v.air_gap_m**2 / (2.0 * k)  # L(0) = 2K'/x0' with K'/x0'² = K/x0²
    k_new = k * (x0 / v.air_gap_m) ** 2
    turns = math.sqrt(2.0 * k_new / (MU_0 * v.pole_area_m2))
    return with_coil(params, coil_model="energy_consistent", air_gap_m=x0, turns=turns)


def pressures(params: PlantParams) -> dict[str, float]:
    c = params.cylinder
    full = params.atmospheric_pressure_pa + (
        c.spring_preload_n + c.spring_rate_n_per_m * c.stroke_m
    ) / (c.piston_area_m2)
    return {"x = 0": params.rest_pressure_pa, "full stroke": full}


def back_emf(params: PlantParams, k: int, i: np.ndarray, x: np.ndarray, v: np.ndarray):
    """i·(dL/dx)·ẋ [V]: applied by the energy-consistent coil, neglected by (2.8)."""
    valve = (params.supply, params.exhaust)[k]
    if valve.energy_consistent:
        dl_dx = 2.0 * valve.magnetic_constant / (valve.air_gap_m - x) ** 2
    else:
        dl_dx = valve.inductance_slope_h_per_m
    return i * dl_dx * v


def flight(params: PlantParams, valve: str, pressure_pa: float, duty: float = 0.5) -> dict:
    """Coil current and plunger motion over the rising stroke of one period at ``duty``."""
    k = A.VALVES.index(valve)
    plant = fixed_pressure_plant(params, pressure_pa)
    duties = (duty, 0.0) if k == 0 else (0.0, duty)
    plant.step(*duties)
    tr = plant.step(*duties, trace=True).trace
    t = tr[:, L.TRACE_TIME]
    i = tr[:, L.TRACE_STATE + L.VALVE_CURRENT[k]]
    x = tr[:, L.TRACE_STATE + L.VALVE_LIFT[k]]
    v = tr[:, L.TRACE_STATE + L.VALVE_VELOCITY[k]]
    rising = np.nonzero((v > 0.0) & (t <= duty * params.period_s))[0]
    if rising.size == 0:
        return {}
    lo, hi = rising[0] - 1, rising[-1] + 1  # seated row before, impact row after
    seg = slice(lo, hi + 1)
    i_peak = i[seg].max()
    i_dip = i[int(np.argmax(i[seg])) + lo : hi + 1].min()
    return {
        "t_lift_ms": t[lo] * 1e3,
        "flight_ms": (t[hi] - t[lo]) * 1e3,
        "v_max": v[seg].max(),
        "i_lift": i[lo],
        "i_peak": i_peak,
        "i_impact": i[hi],
        "dip_ma": (i_peak - i_dip) * 1e3,
        "dip_pct": 100.0 * (i_peak - i_dip) / i_peak,
        "emf_max": back_emf(params, k, i[seg], x[seg], v[seg]).max(),
    }


def energy(params: PlantParams, duty: float = 0.6) -> dict:
    """Energy audit of the supply valve over one period from rest (1 µs steps)."""
    p = params.to_array()
    y = rest_state(params, 0.01)
    y0 = y.copy()
    acc = np.zeros((L.N_VALVES, L.N_ENERGY))
    audit_period(y, p, duty, 0.0, 1e-6, acc, np.zeros(2, dtype=np.int64))
    a = acc[0]
    d_mag = magnetic_energy(p, 0, y) - magnetic_energy(p, 0, y0)
    residual = a[L.EN_ELECTRIC] - d_mag - a[L.EN_MAGNET] - a[L.EN_RESISTIVE] - a[L.EN_CLAMP]
    return {
        "electric_mj": a[L.EN_ELECTRIC] * 1e3,
        "magnet_mj": a[L.EN_MAGNET] * 1e3,
        "impact_mj": a[L.EN_IMPACT] * 1e3,
        "residual_mj": residual * 1e3,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tol", type=float, default=0.0025, help="bisection width of the duties")
    args = ap.parse_args()
    nominal = PlantParams()
    models = {
        "thesis (nominal)": nominal,
        "energy-consistent": with_coil(nominal, coil_model="energy_consistent"),
        "energy-consistent, refit N, x_0": refit(nominal),
    }
    press = pressures(nominal)

    print("## Coil\n")
    print(
        "| model | N | x_0 [mm] | L(0) [H] | L(x_max) [H] | τ = L(0)/R [ms] | F_M(0) at U/R [N] |"
    )
    print("|---|---|---|---|---|---|---|")
    for name, pp in models.items():
        v = pp.supply
        r = v.coil_resistance_at_temperature_ohm
        i = pp.pwm_voltage_v / r
        print(
            f"| {name} | {v.turns:.0f} | {v.air_gap_m * 1e3:.3f} | {v.inductance_at_h(0.0):.3f} | "
            f"{v.inductance_at_h(v.stroke_m):.3f} | {v.inductance_at_h(0.0) / r * 1e3:.2f} | "
            f"{v.magnetic_constant * i * i / v.air_gap_m**2:.2f} |"
        )

    print("\n## Opening-threshold duty (smallest duty giving one opening per period)\n")
    cols = [(valve, pn) for valve in A.VALVES for pn in press]
    print("| model | " + " | ".join(f"{v} at {pn}" for v, pn in cols) + " |")
    print("|---|" + "---|" * len(cols))
    for name, pp in models.items():
        duties = [A.opening_duty(pp, v, press[pn], tol=args.tol) for v, pn in cols]
        print(f"| {name} | " + " | ".join(f"{d:.3f}" for d in duties) + " |")
    print("\n## Re-close limit (duty above which the plunger no longer re-seats, 5.1)\n")
    print("| model | " + " | ".join(f"{v} at {pn}" for v, pn in cols) + " |")
    print("|---|" + "---|" * len(cols))
    for name, pp in models.items():
        duties = [A.reclose_limit_duty(pp, v, press[pn], tol=args.tol) for v, pn in cols]
        print(f"| {name} | " + " | ".join(f"{d:.3f}" for d in duties) + " |")
    print(
        f"\n(pressures: x = 0 {press['x = 0'] / 1e5:.3f} bar, full stroke "
        f"{press['full stroke'] / 1e5:.3f} bar; bisection to {args.tol})"
    )

    print("\n## Coil current during the rising stroke (duty 0.5, pressure held)\n")
    print(
        "| model | valve at | lift-off [ms] | flight [ms] | v_max [m/s] | i lift-off [A] | "
        "i peak [A] | i at impact [A] | dip [mA] | dip [%] | max i·dL/dx·ẋ [V] |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    cases = [("supply", "x = 0"), ("exhaust", "full stroke")]
    for name, pp in models.items():
        for valve, pn in cases:
            f = flight(pp, valve, press[pn])
            if not f:
                print(f"| {name} | {valve} at {pn} | no flight | | | | | | | | |")
                continue
            print(
                f"| {name} | {valve} at {pn} | {f['t_lift_ms']:.2f} | {f['flight_ms']:.2f} | "
                f"{f['v_max']:.2f} | {f['i_lift']:.4f} | {f['i_peak']:.4f} | "
                f"{f['i_impact']:.4f} | {f['dip_ma']:.1f} | {f['dip_pct']:.1f} | "
                f"{f['emf_max']:.1f} |"
            )
    print(
        "\n(thesis row: the back-EMF i·α_L·ẋ that (2.8) neglects; energy-consistent rows: the"
        " EMF the model applies, i·μ0·N²·A_p/(x_0 − x)²·ẋ)"
    )

    print("\n## Energy over one period (supply valve, duty 0.6, from rest at 10 mm)\n")
    print("| model | ∫u·i [mJ] | ∫F_M·ẋ [mJ] | impact loss [mJ] | circuit residual [mJ] |")
    print("|---|---|---|---|---|")
    for name, pp in models.items():
        e = energy(pp)
        print(
            f"| {name} | {e['electric_mj']:.3f} | {e['magnet_mj']:.3f} | {e['impact_mj']:.3f} | "
            f"{e['residual_mj']:.2e} |"
        )
    print(
        "\n(circuit residual = ∫u·i − Δ(½Li²) − ∫F_M·ẋ − ∫R·i²: energy the magnet used but the"
        " circuit never supplied; zero to rounding for an energy-consistent coil)"
    )


if __name__ == "__main__":
    main()
