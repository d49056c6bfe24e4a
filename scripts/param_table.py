"""Print docs/parameters.md: every nominal parameter and the derived quantities that matter.

Values come from the dataclass defaults in ``pneumo_env.params`` and the
provenance from each field's docstring, so the table stays in step with the code:

    .venv/bin/python scripts/param_table.py > docs/parameters.md
    .venv/bin/python scripts/param_table.py --check docs/parameters.md   # exit 1 if stale

Thesis symbols and units are listed here (``SYMBOLS``); a field without an
entry, or an entry without a field, is an error.
"""

from __future__ import annotations

import argparse
import ast
import dataclasses
import inspect
import math
import sys
from pathlib import Path

import pneumo_env.params as params_mod
from pneumo_env.params import CylinderParams, PlantParams, SolverParams, ValveParams

# field -> (thesis symbol, unit). "—" where the thesis has no symbol (our additions).
SYMBOLS: dict[str, dict[str, tuple[str, str]]] = {
    "ValveParams": {
        "coil_resistance_ohm": ("R_0 (5.1)", "Ω"),
        "reference_temperature_k": ("T_0 (5.1)", "K"),
        "resistance_temp_coeff_per_k": ("α (5.1)", "1/K"),
        "coil_temperature_k": ("T_c (5.1)", "K"),
        "inductance_h": ("L_0 (2.7)", "H"),
        "inductance_slope_h_per_m": ("α_L (2.7)", "H/m"),
        "turns": ("N (2.12), (2.13)", "–"),
        "pole_area_m2": ("A_p (2.13)", "m²"),
        "air_gap_m": ("x_0 (2.12)", "m"),
        "stroke_m": ("x_p,max (2.15)", "m"),
        "plunger_mass_kg": ("m_p (2.15)", "kg"),
        "spring_rate_n_per_m": ("k_p (2.15)", "N/m"),
        "spring_preload_n": ("F_pld (2.15)", "N"),
        "damping_n_s_per_m": ("b_p (2.15)", "N·s/m"),
        "orifice_diameter_m": ("d_o (2.14), (2.16)", "m"),
        "discharge_coefficient": ("C_d (2.19)", "–"),
        "off_phase": ("u_pwm off-phase (5.7)", "–"),
        "diode_drop_v": ("— (5.7)", "V"),
        "clamp_voltage_v": ("— (5.7)", "V"),
        "open_threshold_fraction": ("—", "fraction of x_p,max"),
        "coil_model": ("— ((2.6)-(2.8), (2.13))", "–"),
        "leakage_inductance_h": ("— (L_leak)", "H"),
    },
    "CylinderParams": {
        "piston_area_m2": ("A_cyl (2.23)", "m²"),
        "stroke_m": ("x_cyl,max (2.23)", "m"),
        "piston_mass_kg": ("m_piston (2.23)", "kg"),
        "spring_rate_n_per_m": ("k_cyl (2.23)", "N/m"),
        "spring_preload_n": ("F_cylpld (2.23)", "N"),
        "static_friction_n": ("F_s (2.24)", "N"),
        "coulomb_friction_n": ("F_c, Coulomb part of F(v) (2.24), not in the thesis", "N"),
        "viscous_friction_n_s_per_m": ("b, viscous part of F(v) (2.24)", "N·s/m"),
        "karnopp_band_m_s": ("Δv (2.24)", "m/s"),
        "dead_volume_m3": ("V_d (2.27)", "m³"),
        "heat_conductance_w_per_k": ("— (h·A, 5.3)", "W/K"),
    },
    "SolverParams": {
        "fine_step_s": ("—", "s"),
        "piston_step_s": ("—", "s"),
        "coarse_step_s": ("—", "s"),
    },
    "PlantParams": {
        "supply": ("(2.28)", "block"),
        "exhaust": ("(2.29)", "block"),
        "cylinder": ("(2.23)-(2.27)", "block"),
        "supply_pressure_pa": ("P_sup (2.28d)", "Pa (abs)"),
        "atmospheric_pressure_pa": ("P_atm (2.23), (2.29d)", "Pa"),
        "air_temperature_k": ("T_air (2.19), (2.27)", "K"),
        "gas_constant_j_per_kg_k": ("R (2.19), (2.27)", "J/(kg·K)"),
        "heat_capacity_ratio": ("γ (2.18), (2.20)", "–"),
        "pwm_voltage_v": ("U, high level of u_pwm (2.28a)", "V"),
        "pwm_frequency_hz": ("1/T (2.1)", "Hz"),
        "psi_linear_above": ("P_r above which Ψ is linear (Fig. 2.11)", "–"),
        "thermal_model": ("— (5.3)", "bool"),
        "solver": ("—", "block"),
    },
}


def field_docstrings(cls: type) -> dict[str, str]:
    """The string literal that follows each annotated field in the class body."""
    tree = ast.parse(inspect.getsource(params_mod))
    for node in tree.body:
        if isinstance(node, ast.ClassDef) and node.name == cls.__name__:
            out: dict[str, str] = {}
            body = node.body
            for a, b in zip(body, body[1:], strict=False):
                if (
                    isinstance(a, ast.AnnAssign)
                    and isinstance(a.target, ast.Name)
                    and isinstance(b, ast.Expr)
                    and isinstance(b.value, ast.Constant)
                    and isinstance(b.value.value, str)
                ):
                    out[a.target.id] = b.value.value
            return out
    raise LookupError(cls.__name__)


def _clean(doc: str) -> str:
    text = " ".join(doc.split())
    text = text.replace("``", "`").replace("|", "\\|")
    return text


def fmt(value) -> str:
    if isinstance(value, bool):
        return f"`{value}`"
    if isinstance(value, str):
        return f"`{value!r}`"
    if isinstance(value, float):
        if value == 0.0:
            return "0"
        a = abs(value)
        if 1e-3 <= a < 1e5:
            return f"{value:.6g}"
        return f"{value:.4g}".replace("e-0", "e-").replace("e+0", "e").replace("e+", "e")
    return str(value)


def _check_symbols(cls: type) -> None:
    names = [f.name for f in dataclasses.fields(cls)]
    table = SYMBOLS[cls.__name__]
    missing = [n for n in names if n not in table]
    extra = [n for n in table if n not in names]
    if missing or extra:
        raise SystemExit(
            f"scripts/param_table.py SYMBOLS out of step with {cls.__name__}: "
            f"missing {missing}, extra {extra}"
        )


def param_rows(cls: type, instances: list, prefix: str) -> list[str]:
    _check_symbols(cls)
    docs = field_docstrings(cls)
    rows = []
    for f in dataclasses.fields(cls):
        if f.name in ("supply", "exhaust", "cylinder", "solver"):
            continue
        sym, unit = SYMBOLS[cls.__name__][f.name]
        vals = [getattr(obj, f.name) for obj in instances]
        value = fmt(vals[0]) if all(v == vals[0] for v in vals) else " / ".join(map(fmt, vals))
        doc = _clean(docs.get(f.name, ""))
        rows.append(f"| {sym} | `{prefix}{f.name}` | {value} | {unit} | {doc} |")
    return rows


HEADER = "| symbol | field | value | unit | provenance |\n|---|---|---|---|---|"


def derived(pp: PlantParams) -> list[tuple[str, str, str, str]]:
    """(quantity, formula, value, unit) rows computed from the nominal set."""
    out = []
    dp_full = pp.supply_pressure_pa - pp.atmospheric_pressure_pa
    u = pp.pwm_voltage_v
    for name in ("supply", "exhaust"):
        v = getattr(pp, name)
        r = v.coil_resistance_at_temperature_ohm
        tau = v.inductance_h / r
        i_max = u / r
        k = v.magnetic_constant
        f_prs = v.orifice_area_m2 * dp_full
        f_seat = k * i_max**2 / v.air_gap_m**2
        f_lift = k * i_max**2 / (v.air_gap_m - v.stroke_m) ** 2
        # Current at which a seated plunger lifts off, no pressure help / full ΔP help.
        i_off_0 = v.air_gap_m * math.sqrt(v.spring_preload_n / k)
        need = v.spring_preload_n - f_prs
        i_off_full = v.air_gap_m * math.sqrt(need / k)
        t_off_0 = tau * math.log(i_max / (i_max - i_off_0)) if i_off_0 < i_max else math.inf
        t_off_full = (
            tau * math.log(i_max / (i_max - i_off_full)) if i_off_full < i_max else math.inf
        )
        # Holding current at full lift against spring + preload (no pressure force).
        f_hold = v.spring_preload_n + v.spring_rate_n_per_m * v.stroke_m
        i_hold = (v.air_gap_m - v.stroke_m) * math.sqrt(f_hold / k)
        curtain = math.pi * v.orifice_diameter_m * v.stroke_m
        out += [
            (f"{name}: coil resistance at T_c", "R_c = R_0(1 + α(T_c − T_0)) (5.1)", fmt(r), "Ω"),
            (f"{name}: coil time constant", "τ = L_0 / R_c", fmt(tau * 1e3), "ms"),
            (f"{name}: maximum coil current", "U / R_c", fmt(i_max), "A"),
            (f"{name}: coil power at U", "U² / R_c", fmt(u * u / r), "W"),
            (f"{name}: magnetic constant", "μ0·A_p·N²/2 (2.13)", fmt(k), "N·m²/A²"),
            (
                f"{name}: magnetic force, full current, seated",
                "μ0·A_p·N²·(U/R_c)² / (2·x_0²) (2.13)",
                fmt(f_seat),
                "N",
            ),
            (
                f"{name}: magnetic force, full current, full lift",
                "μ0·A_p·N²·(U/R_c)² / (2·(x_0 − x_p,max)²)",
                fmt(f_lift),
                "N",
            ),
            (f"{name}: spring preload", "F_pld", fmt(v.spring_preload_n), "N"),
            (
                f"{name}: pressure force at full ΔP",
                "π(d_o/2)²·(P_sup − P_atm) (2.14)",
                fmt(f_prs),
                "N",
            ),
            (
                f"{name}: preload margin over full-ΔP pressure force",
                "F_pld / F_prs",
                fmt(v.spring_preload_n / f_prs),
                "–",
            ),
            (
                f"{name}: lift-off current, ΔP = 0",
                "x_0·√(F_pld / (μ0·A_p·N²/2))",
                fmt(i_off_0),
                "A",
            ),
            (
                f"{name}: lift-off current, full ΔP",
                "x_0·√((F_pld − F_prs) / (μ0·A_p·N²/2))",
                fmt(i_off_full),
                "A",
            ),
            (
                f"{name}: lift-off delay from rest, ΔP = 0",
                "τ·ln(i_max / (i_max − i_lift))",
                fmt(t_off_0 * 1e3),
                "ms",
            ),
            (
                f"{name}: lift-off delay from rest, full ΔP",
                "τ·ln(i_max / (i_max − i_lift))",
                fmt(t_off_full * 1e3),
                "ms",
            ),
            (
                f"{name}: holding current at full lift, ΔP = 0",
                "(x_0 − x_p,max)·√((F_pld + k_p·x_p,max) / (μ0·A_p·N²/2))",
                fmt(i_hold),
                "A",
            ),
            (
                f"{name}: gap inductance seated / at full lift (energy-consistent coil)",
                "L_leak + μ0·N²·A_p/(x_0 − x_p), x_p = 0 / x_p,max, from (2.4), (2.12)",
                f"{fmt(v.leakage_inductance_h + 2 * k / v.air_gap_m)} / "
                f"{fmt(v.leakage_inductance_h + 2 * k / (v.air_gap_m - v.stroke_m))}",
                "H",
            ),
            (
                f"{name}: magnet work over a stroke at full current",
                "∫F_M dx = μ0·A_p·N²·(U/R_c)²/2·(1/(x_0 − x_p,max) − 1/x_0) (2.13)",
                fmt(k * i_max**2 * (1 / (v.air_gap_m - v.stroke_m) - 1 / v.air_gap_m) * 1e3),
                "mJ",
            ),
            (
                f"{name}: curtain / port area at full lift",
                "π·d_o·x_p,max / (π·d_o²/4) (2.16)",
                fmt(curtain / v.orifice_area_m2),
                "–",
            ),
        ]
    c = pp.cylinder
    g = pp.heat_capacity_ratio
    p_cr = (2.0 / (g + 1.0)) ** (g / (g - 1.0))
    psi_ch = math.sqrt(g * (2.0 / (g + 1.0)) ** ((g + 1.0) / (g - 1.0)))
    p_rest = pp.rest_pressure_pa
    p_full = (
        pp.atmospheric_pressure_pa
        + (c.spring_preload_n + c.spring_rate_n_per_m * c.stroke_m) / c.piston_area_m2
    )
    x_reach = min(
        c.stroke_m,
        max(0.0, (dp_full * c.piston_area_m2 - c.spring_preload_n) / c.spring_rate_n_per_m),
    )
    v_max = c.dead_volume_m3 + c.piston_area_m2 * c.stroke_m
    out += [
        ("PWM period", "T = 1 / f_pwm", fmt(pp.period_s * 1e3), "ms"),
        ("critical pressure ratio", "P_cr = (2/(γ+1))^(γ/(γ−1)) (2.18)", fmt(p_cr), "–"),
        ("choked flow function", "Ψ(P_r ≤ P_cr) (2.20)", fmt(psi_ch), "–"),
        (
            "rest pressure at x = 0",
            "P_atm + F_cylpld / A_cyl (thesis 5.5: ≈ 2 bar)",
            fmt(p_rest),
            "Pa",
        ),
        (
            "pressure at which a piston at rest leaves x = 0",
            "P_atm + (F_cylpld + F_s) / A_cyl (static friction (2.24))",
            fmt(p_rest + c.static_friction_n / c.piston_area_m2),
            "Pa",
        ),
        (
            "balance pressure at full stroke",
            "P_atm + (F_cylpld + k_cyl·x_cyl,max) / A_cyl",
            fmt(p_full),
            "Pa",
        ),
        (
            "static reach at full supply pressure",
            "min(x_cyl,max, ((P_sup − P_atm)·A_cyl − F_cylpld) / k_cyl)",
            fmt(x_reach * 1e3),
            "mm",
        ),
        (
            "static-friction pressure band",
            "± F_s / A_cyl (2.24)",
            fmt(c.static_friction_n / c.piston_area_m2),
            "Pa",
        ),
        (
            "piston natural frequency",
            "√(k_cyl / m_piston) / 2π",
            fmt(math.sqrt(c.spring_rate_n_per_m / c.piston_mass_kg) / (2 * math.pi)),
            "Hz",
        ),
        (
            "piston damping ratio (viscous part)",
            "b / (2·√(k_cyl·m_piston))",
            fmt(
                c.viscous_friction_n_s_per_m
                / (2 * math.sqrt(c.spring_rate_n_per_m * c.piston_mass_kg))
            ),
            "–",
        ),
        (
            "isothermal gas stiffness at mid stroke",
            "k_gas = P·A_cyl² / V at the mid-stroke balance pressure, from (2.27)",
            fmt(_gas_stiffness(pp)),
            "N/m",
        ),
        (
            "piston damping ratio incl. gas stiffness, mid stroke",
            "b / (2·√((k_cyl + k_gas)·m_piston))",
            fmt(
                c.viscous_friction_n_s_per_m
                / (2 * math.sqrt((c.spring_rate_n_per_m + _gas_stiffness(pp)) * c.piston_mass_kg))
            ),
            "–",
        ),
        ("gas volume at x = 0", "V_d", fmt(c.dead_volume_m3 * 1e6), "cm³"),
        ("gas volume at full stroke", "V_d + A_cyl·x_cyl,max", fmt(v_max * 1e6), "cm³"),
        (
            "gas thermal time constant at mid stroke (thermal model)",
            "m·c_v / (h·A), m = P·V/(R·T) at the mid-stroke balance pressure",
            fmt(_thermal_tau(pp)),
            "s",
        ),
    ]
    return out


def _mid_stroke(pp: PlantParams) -> tuple[float, float]:
    """(balance pressure, gas volume) at mid stroke."""
    c = pp.cylinder
    x = 0.5 * c.stroke_m
    p = (
        pp.atmospheric_pressure_pa
        + (c.spring_preload_n + c.spring_rate_n_per_m * x) / c.piston_area_m2
    )
    return p, c.dead_volume_m3 + c.piston_area_m2 * x


def _gas_stiffness(pp: PlantParams) -> float:
    p, vol = _mid_stroke(pp)
    return p * pp.cylinder.piston_area_m2**2 / vol


def _thermal_tau(pp: PlantParams) -> float:
    c = pp.cylinder
    if c.heat_conductance_w_per_k <= 0.0:
        return math.inf
    p, vol = _mid_stroke(pp)
    r = pp.gas_constant_j_per_kg_k
    mass = p * vol / (r * pp.air_temperature_k)
    cv = r / (pp.heat_capacity_ratio - 1.0)
    return mass * cv / c.heat_conductance_w_per_k


def render(pp: PlantParams | None = None) -> str:
    pp = pp or PlantParams()
    lines = [
        "# Parameters of the nominal plant",
        "",
        "<!-- Generated by scripts/param_table.py from pneumo_env/params.py; do not edit by hand.",
        "     Regenerate: .venv/bin/python scripts/param_table.py > docs/parameters.md -->",
        "",
        "The thesis (Håkansson & Johansson 2007) publishes the model but no parameter values.",
        "Every value below is the dataclass default in `pneumo_env/params.py`; the provenance",
        "column is that field's docstring. Symbols follow the thesis's chapter 2 (equation",
        "numbers in brackets); `—` marks a parameter the thesis does not have. SI units,",
        "pressures absolute.",
        "",
        "## Valves (`supply`, `exhaust`: one `ValveParams` each, thesis 2.3)",
        "",
        "Where the two valves differ the value reads `supply / exhaust`.",
        "",
        HEADER,
        *param_rows(ValveParams, [pp.supply, pp.exhaust], "supply/exhaust."),
        "",
        "## Cylinder (`cylinder`: `CylinderParams`, thesis 2.4)",
        "",
        HEADER,
        *param_rows(CylinderParams, [pp.cylinder], "cylinder."),
        "",
        "## Supply, air and PWM (`PlantParams`)",
        "",
        HEADER,
        *param_rows(PlantParams, [pp], ""),
        "",
        "## Solver (`solver`: `SolverParams`)",
        "",
        HEADER,
        *param_rows(SolverParams, [pp.solver], "solver."),
        "",
        "## Derived quantities",
        "",
        "Computed from the values above (both valves at the nominal coil temperature; full",
        "ΔP = P_sup − P_atm; U = PWM high level). The lift-off delays ignore the pressure",
        "change during the rise and the inductance change with lift.",
        "",
        "| quantity | formula | value | unit |",
        "|---|---|---|---|",
        *[f"| {q} | {f} | {v} | {u} |" for q, f, v, u in derived(pp)],
        "",
    ]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", metavar="FILE", help="exit 1 if FILE differs from the output")
    args = ap.parse_args(argv)
    text = render()
    if args.check:
        current = Path(args.check).read_text(encoding="utf-8")
        if current != text:
            print(f"{args.check} is out of date; regenerate with scripts/param_table.py")
            return 1
        return 0
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
