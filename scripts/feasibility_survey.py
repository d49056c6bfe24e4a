"""How often does a randomisation draw an infeasible plant, and which parameters cause it?

For each seed 0 … N−1 the first draw of ``--config`` (default: ``randomization.TRAINING``)
from ``np.random.default_rng(seed)`` (the generator ``env.reset(seed=seed)`` gives the env) is
assessed by :func:`pneumo_env.feasibility.assess`. The infeasible fraction is the fraction of
seeds whose episode ``infeasible="redraw"`` changes. Each infeasible draw is then attributed:
every randomised quantity is reset to its base value in turn, and the table counts how often
that alone makes the plant feasible. Coil off-phase (diode), discharge coefficient and sensor
noise do not enter the closed form, so they never cause a verdict.

Two base sets: ``current`` (the nominal as of this script: N = 4400, d_o = 2.0 mm,
F_pld = 4.6 N, x_p,max = 0.5 mm, C_d,exh = 0.8, k_cyl = 27 kN/m) and ``v1`` (the candidate:
4050, 2.19 mm, 4.90 N, 0.475 mm, 0.64, 31.2 kN/m). Both are written out explicitly, so the
figures do not move when the package defaults do.

    PYTHONPATH=$PWD .venv/bin/python scripts/feasibility_survey.py --draws 10000
"""

from __future__ import annotations

import argparse
import dataclasses

import numpy as np

from pneumo_env.feasibility import REQUIRED_POSITION_RANGE, assess
from pneumo_env.params import PlantParams, plant_params
from pneumo_env.plant import Plant
from pneumo_env.randomization import TRAINING, make_randomization

SETS = ("v0", "v1")
"""The nominal plant versions the survey runs on (:func:`pneumo_env.params.plant_params`)."""


def parameter_set(name: str) -> PlantParams:
    """The nominal parameter set of plant version ``name``."""
    return plant_params(name)


def _reset_one(draw: PlantParams, base: PlantParams, what: str) -> PlantParams:
    """``draw`` with one randomised quantity put back to its ``base`` value."""
    if what == "supply_pressure":
        return draw.replace(supply_pressure_pa=base.supply_pressure_pa)
    if what == "friction":
        return draw.replace(cylinder=base.cylinder)
    valve, field = what.split(".")
    names = {
        "temperature": "coil_temperature_k",
        "R_0": "coil_resistance_ohm",
        "preload": "spring_preload_n",
    }[field]
    v = dataclasses.replace(getattr(draw, valve), **{names: getattr(getattr(base, valve), names)})
    return draw.replace(**{valve: v})


def worst_corner(base: PlantParams, config, valve: str | None) -> PlantParams:
    """The corner of ``config``'s ranges worst for ``valve`` (None: coils nominal).

    Hottest coil, highest R_0 and preload on that valve; lowest supply pressure and highest
    friction in every case.
    """
    changes = {}
    if config.supply_pressure_pa is not None:
        changes["supply_pressure_pa"] = config.supply_pressure_pa[0]
    if config.friction_scale is not None:
        f = config.friction_scale[1]
        c = base.cylinder
        changes["cylinder"] = dataclasses.replace(
            c,
            static_friction_n=c.static_friction_n * f,
            coulomb_friction_n=c.coulomb_friction_n * f,
            viscous_friction_n_s_per_m=c.viscous_friction_n_s_per_m * f,
        )
    if valve is not None:
        v = getattr(base, valve)
        temps = getattr(config, f"{valve}_coil_temperature_c")
        changes[valve] = dataclasses.replace(
            v,
            coil_temperature_k=(temps[1] + 273.15) if temps else v.coil_temperature_k,
            coil_resistance_ohm=v.coil_resistance_ohm * (1 + config.coil_resistance_spread),
            spring_preload_n=v.spring_preload_n * (1 + config.spring_preload_spread),
        )
    return base.replace(**changes)


def issue_example(base: PlantParams) -> PlantParams:
    """The issue's plant: exhaust coil at 110 °C with R_c = 155 Ω, diode, +12 % preload."""
    v = base.exhaust
    t_k = 110.0 + 273.15
    r_0 = 155.0 / (1.0 + v.resistance_temp_coeff_per_k * (t_k - v.reference_temperature_k))
    hot = dataclasses.replace(
        v,
        coil_temperature_k=t_k,
        coil_resistance_ohm=r_0,
        off_phase="diode",
        spring_preload_n=1.12 * v.spring_preload_n,
    )
    return base.replace(exhaust=hot)


def p_control_end(params: PlantParams, start: float, gain: float, periods: int = 500) -> float:
    """Position [fraction of stroke] after u = gain·(0 − x) (6.1)-(6.2) from rest at start."""
    stroke = params.cylinder.stroke_m
    plant = Plant(params, position_m=start * stroke)
    for _ in range(periods):
        u = min(max(-gain * plant.piston_position_m / stroke, -1.0), 1.0)
        plant.step(max(u, 0.0), max(-u, 0.0))
    return plant.piston_position_m / stroke


CAUSES = (
    "exhaust.temperature",
    "exhaust.R_0",
    "exhaust.preload",
    "supply.temperature",
    "supply.R_0",
    "supply.preload",
    "supply_pressure",
    "friction",
)


def survey(base: PlantParams, config, draws: int) -> None:
    rows = []
    for seed in range(draws):
        params, _ = config._draw(np.random.default_rng(seed), base)
        rows.append((params, assess(params)))
    bad = [(p, f) for p, f in rows if not f.feasible]
    req_lo, req_hi = REQUIRED_POSITION_RANGE
    low = sum(f.position_low > req_lo for _, f in rows)
    high = sum(f.position_high < req_hi for _, f in rows)
    both = sum(f.position_low > req_lo and f.position_high < req_hi for _, f in rows)
    print(f"  infeasible first draws: {len(bad)}/{draws} = {100 * len(bad) / draws:.3f} %")
    print(f"    low end (x_lo > {req_lo}): {low}; high end (x_hi < {req_hi}): {high}; both: {both}")
    lows = np.array([f.position_low for _, f in rows])
    highs = np.array([f.position_high for _, f in rows])
    print(
        f"  x_lo > 0: {np.mean(lows > 0) * 100:.3f} %, max x_lo {lows.max():.3f}; "
        f"x_hi < 1 (full stroke out of reach): {np.mean(highs < 1) * 100:.3f} %, "
        f"min x_hi {highs.min():.3f}, 1st percentile {np.percentile(highs, 1):.3f}"
    )
    short = [f for _, f in rows if f.position_high < 1.0]
    by_valve = sum(
        f.pressure_high_pa < p.supply_pressure_pa for p, f in rows if f.position_high < 1
    )
    print(
        f"  full stroke out of reach: {len(short)} draws; {len(short) - by_valve} of them with "
        f"P_hi = P_sup (supply pressure, friction and spring alone), {by_valve} with the supply "
        "valve unable to open up to P_sup"
    )
    for hi in (0.9, 1.0):
        n = sum(f.position_low > req_lo or f.position_high < hi for _, f in rows)
        print(f"  with required range ({req_lo}, {hi}): {100 * n / draws:.3f} % infeasible")
    print(f"  expected draws per reset with 'redraw': {draws / (draws - len(bad)):.3f}")
    for valve in ("exhaust", "supply"):
        for hot in (100.0, 110.0):
            sel = [f for p, f in rows if getattr(p, valve).coil_temperature_k - 273.15 > hot]
            share = sum(not f.feasible for f in sel) / max(len(sel), 1)
            print(
                f"  {valve} coil above {hot:g} °C: {len(sel)} draws, "
                f"{100 * share:.1f} % of them infeasible"
            )
    if not bad:
        return
    print("  single quantity reset to base that makes an infeasible draw feasible:")
    for cause in CAUSES:
        fixed = sum(assess(_reset_one(p, base, cause)).feasible for p, _ in bad)
        print(f"    {cause:22s} {fixed:5d}/{len(bad)} = {100 * fixed / len(bad):5.1f} %")
    for end, sel in (
        ("low end", [(p, f) for p, f in bad if f.position_low > req_lo]),
        ("high end", [(p, f) for p, f in bad if f.position_high < req_hi]),
    ):
        if not sel:
            continue
        t_exh = [p.exhaust.coil_temperature_k - 273.15 for p, _ in sel]
        r_exh = [p.exhaust.coil_resistance_at_temperature_ohm for p, _ in sel]
        t_sup = [p.supply.coil_temperature_k - 273.15 for p, _ in sel]
        p_sup = [p.supply_pressure_pa / 1e5 for p, _ in sel]
        f_s = [p.cylinder.static_friction_n / base.cylinder.static_friction_n for p, _ in sel]
        print(
            f"  {end} ({len(sel)}): exhaust coil {min(t_exh):.0f}..{max(t_exh):.0f} °C "
            f"(R_c {min(r_exh):.0f}..{max(r_exh):.0f} Ω), supply coil "
            f"{min(t_sup):.0f}..{max(t_sup):.0f} °C, P_sup {min(p_sup):.2f}..{max(p_sup):.2f} "
            f"bar, friction ×{min(f_s):.2f}..{max(f_s):.2f}"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--draws", type=int, default=10_000)
    parser.add_argument("--sets", nargs="+", default=list(SETS), choices=SETS)
    parser.add_argument("--config", default=None, help="randomisation name or YAML (TRAINING)")
    args = parser.parse_args()
    config = TRAINING if args.config is None else make_randomization(args.config)
    for name in args.sets:
        base = parameter_set(name)
        print(f"{name} base, {args.draws} first draws, required range {REQUIRED_POSITION_RANGE}:")
        nominal = assess(base, simulate=True)
        d = nominal.opening_duties
        print(
            f"  nominal: feasible={nominal.feasible}, "
            f"[{nominal.position_low:.3f}, {nominal.position_high:.3f}]; opening duties "
            f"supply {d.supply_retracted:.3f} (x = 0) / {d.supply_extended:.3f} (full stroke), "
            f"exhaust {d.exhaust_retracted:.3f} / {d.exhaust_extended:.3f}"
        )
        example = issue_example(base)
        f = assess(example, simulate=True)
        print(
            f"  issue example: P_lo = {f.pressure_low_pa / 1e5:.3f} bar, "
            f"[{f.position_low:.3f}, {f.position_high:.3f}], exhaust opening duty "
            f"{f.opening_duties.exhaust_retracted:.3f} (x = 0) / "
            f"{f.opening_duties.exhaust_extended:.3f} (full stroke)"
        )
        for gain in (3.0, 10.0):
            ends = [p_control_end(example, x0, gain) for x0 in (0.3, 0.6, 0.9)]
            print(
                f"    reference 0, P control K = {gain:g} from rest at 0.3 / 0.6 / 0.9: ends at "
                + " / ".join(f"{x:.3f}" for x in ends)
            )
        for end in ("exhaust", "supply"):
            c = assess(worst_corner(base, config, end))
            print(
                f"  worst {end} corner of the ranges ({end} coil hottest, R_0 and preload high, "
                f"lowest supply pressure, highest friction): x_lo = {c.position_low:.3f}, "
                f"x_hi = {c.position_high:.3f}"
            )
        corner = worst_corner(base, config, None)
        c = assess(corner, simulate=True)
        d = c.opening_duties
        print(
            f"  lowest supply pressure {corner.supply_pressure_pa / 1e5:.2f} bar, highest "
            f"friction, nominal coils: x_hi = {c.position_high:.4f} of stroke; opening duties "
            f"supply {d.supply_retracted:.3f} / {d.supply_extended:.3f}, "
            f"exhaust {d.exhaust_retracted:.3f} / {d.exhaust_extended:.3f}"
        )
        survey(base, config, args.draws)


if __name__ == "__main__":
    main()
