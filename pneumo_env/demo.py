"""The README's main job on built-in defaults.

1. The plant: the thesis's Figure 5.6 experiment simulated (``fig5_6_fill_then_vent.png``),
   the chapter-5 properties measured on the nominal plant (``properties.md``) and the plant
   parameters used (``config.yaml``).
2. The comparison: every thesis controller and the shipped trained agents of
   :data:`DEMO_AGENTS` on a slice of the benchmark suite (:data:`DEMO_SUITE`: both driving
   families, the nominal and the default-randomised plant, three TEST seeds each) through
   ``pneumo-env evaluate`` (``comparison/scoreboard.md``, ``report.html``, Pareto PNGs,
   CSVs, ``run.json``). The whole suite: ``pneumo-env evaluate`` with no arguments.
"""

from __future__ import annotations

import dataclasses
import time
from pathlib import Path

import numpy as np

from pneumo_env import analysis as A
from pneumo_env.errors import UserError
from pneumo_env.files import savefig, write_text
from pneumo_env.params import PlantParams, plant_params
from pneumo_env.physics import layout as L
from pneumo_env.plant import Plant


def _fill_vent_trace(params: PlantParams, duty: float, fill: int, vent: int):
    plant = Plant(params)
    rows, ends = [], []
    for k in range(fill + vent):
        r = plant.step(duty, 0.0, trace=True) if k < fill else plant.step(0.0, duty, trace=True)
        tr = r.trace.copy()
        tr[:, 0] += plant.time_s - params.period_s
        rows.append(tr)
        ends.append((plant.time_s, *r.openings))
    return np.concatenate(rows), np.array(ends)


def plot_fill_vent(
    params: PlantParams, path: Path, duty: float = 0.5, fill: int = 25, vent: int = 40
) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tr, ends = _fill_vent_trace(params, duty, fill, vent)
    t = tr[:, 0]
    fig, ax = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
    ax[0].plot(t, tr[:, 1 + L.X_CYL] * 1e3, color="k")
    ax[0].axvline(fill * params.period_s, color="grey", ls="--", lw=0.8)
    ax[0].set_ylabel("piston position [mm]")
    ax[0].set_title(f"Figure 5.6, simulated: {duty:.0%} on the supply valve, then on the exhaust")
    ax[1].plot(t, tr[:, 1 + L.P_CYL] / 1e5, color="tab:blue")
    ax[1].set_ylabel("cylinder pressure [bar abs]")
    ax[2].plot(t, tr[:, 1 + L.I_SUP] * 1e3, label="supply", color="tab:green")
    ax[2].plot(t, tr[:, 1 + L.I_EXH] * 1e3, label="exhaust", color="tab:red")
    ax[2].set_ylabel("coil current [mA]")
    ax[2].legend(loc="upper right")
    ax[3].plot(t, tr[:, 1 + L.X_SUP] * 1e3, color="tab:green")
    ax[3].plot(t, tr[:, 1 + L.X_EXH] * 1e3, color="tab:red")
    ax[3].set_ylabel("plunger lift [mm]")
    ax[3].set_xlabel("time [s]")
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    savefig(fig, path, dpi=110)
    plt.close(fig)


PULSE_DUTY = 0.40
"""Duty of the Figure 5.7 pulses. The thesis gives none; 40 % is clearly above both valves'
opening thresholds at both ends of the stroke by both criteria (v1: at most 34.8 % for a 90 %
lift), so every pulse opens its valve. At 30 % the exhaust valve would sit on its own threshold
near x = 0 (~30 %, thesis 6.6.1) and the pulses would test the threshold, not the flow."""


def full_stroke_pressure_pa(params: PlantParams) -> float:
    """Cylinder pressure that holds the piston at full stroke against the spring [Pa]."""
    c = params.cylinder
    return (
        params.atmospheric_pressure_pa
        + (c.spring_rate_n_per_m * c.stroke_m + c.spring_preload_n) / c.piston_area_m2
    )


def measure_properties(params: PlantParams) -> list[tuple[str, str, str]]:
    """(property, thesis, this plant) rows for the chapter-5 facts."""
    p_x0 = params.rest_pressure_pa
    p_full = full_stroke_pressure_pa(params)
    rows = []
    for valve in ("supply", "exhaust"):
        thesis = "~20 % / ~30 %" if valve == "supply" else "~30 % / ~20 %"
        for lift, label in ((None, "leaves its seat (5 % lift)"), (0.9, "reaches 90 % lift")):
            lo = A.opening_duty(params, valve, p_x0, lift_fraction=lift)
            hi = A.opening_duty(params, valve, p_full, lift_fraction=lift)
            rows.append(
                (
                    f"{valve} valve opens, plunger {label} (x = 0 / full stroke)",
                    thesis,
                    f"{lo:.1%} / {hi:.1%}",
                )
            )
        lim_lo = A.reclose_limit_duty(params, valve, p_x0)
        lim_hi = A.reclose_limit_duty(params, valve, p_full)
        rows.append(
            (
                f"{valve} valve no longer re-closes above (x = 0 / full)",
                "~80-85 %",
                f"{lim_lo:.1%} / {lim_hi:.1%}",
            )
        )
    fv = A.fill_then_vent(params)
    rows.append(
        (
            "exhaust openings at 50 % before the piston moves (Fig. 5.6)",
            "about 5",
            str(fv["openings_before_motion"]),
        )
    )
    rows.append(
        (
            "pressure when the piston leaves x = 0 (5.5)",
            "~2 bar",
            f"{A.pressure_when_piston_leaves_x0(params) / 1e5:.2f} bar",
        )
    )
    stroke = params.cylinder.stroke_m
    sup = np.diff(A.pulse_steps(params, "supply", PULSE_DUTY, 6)) * 1e3
    exh = -np.diff(A.pulse_steps(params, "exhaust", PULSE_DUTY, 6, start_position_m=stroke))
    rows.append(
        (
            f"{PULSE_DUTY:.0%} supply pulse steps from x = 0 [mm] (Fig. 5.7)",
            "shrinking",
            " ".join(f"{v:.2f}" for v in sup),
        )
    )
    rows.append(
        (
            f"{PULSE_DUTY:.0%} exhaust pulse steps from full stroke [mm] (Fig. 5.7)",
            "near-equal",
            " ".join(f"{v:.2f}" for v in exh[1:] * 1e3),
        )
    )
    diode = params.replace(supply=dataclasses.replace(params.supply, off_phase="diode"))
    rows.append(
        (
            "supply open after falling edge, 50 %, 3 bar: clamp / diode (5.7)",
            "longer with diode",
            f"{A.open_time_after_edge(params, 'supply', 0.5, 3e5) * 1e3:.1f} ms / "
            f"{A.open_time_after_edge(diode, 'supply', 0.5, 3e5) * 1e3:.1f} ms",
        )
    )
    return rows


def properties_table(versions: tuple[str, ...] = ("v1", "v0")) -> str:
    """The Markdown table of :func:`measure_properties`, one column per plant version."""
    columns = [measure_properties(plant_params(v)) for v in versions]
    head = "| property | thesis | " + " | ".join(f"plant {v}" for v in versions) + " |"
    lines = [head, "|---|---|" + "---|" * len(versions)]
    for k, (name, thesis, _) in enumerate(columns[0]):
        lines.append(f"| {name} | {thesis} | " + " | ".join(c[k][2] for c in columns) + " |")
    return "\n".join(lines)


COMPARISON_POLICIES = (
    "pid",
    "fuzzy_i",
    "p_feedforward",
    "gain_scheduled",
    "resistance_feedforward",
)


DEMO_AGENTS = (
    "v1_dagger_polish_ppo", "v1_dagger_anchor_ppo", "v1_dagger_h16_ppo", "v1_dagger_fine_ppo",
    "v1_dagger_feat300_ppo", "v1_dagger_feat_ppo", "v1_dagger_ppo", "v1_dagger_ppo_w1",
    "v1_dagger_ppo_mix", "v1_dagger_l1_ppo", "v1_residual_pid", "v1_residual_fuzzy",
    "v1_ppo_scratch", "v1_sac_scratch",
)  # fmt: skip
"""The shipped agents the demo compares (``agents/shipped/<name>/``, package data): DAgger
from the lookahead oracle fine-tuned by PPO (opening weight 0.5 and 1, and 0.5 trained on a
default + harsh plant-set mixture; an L1-regressed student fine-tuned at 0.25 on that
mixture; the same with magnified-error inputs, agents/features.py, gains 100 and 300; and
the gain-300 student of the fine-band oracle, fine-tuned exploring with a smaller noise;
and the same from a 256x256 student with 16 past periods; and PPO from the 256x256 student
of the ramp-planning oracle, anchored to that student, with openings priced 8x on the moving
references; and that agent polished: PPO from it at a fifth of the learning rate, anchored to
itself, harder on the holding references, with openings priced 16x on the moving ones),
residual PPO on PID and on fuzzy-I, PPO and SAC from scratch, all trained on plant v1 and
the suite's TRAIN split (docs/agents.md). A missing one is an error.
``python scripts/ship_agents.py`` rebuilds them from ``runs/``."""


def shipped_agents(names: tuple[str, ...] | None = None) -> list[str]:
    """``agent:<name>`` for each of ``names`` (default :data:`DEMO_AGENTS`): resolved (or
    refused, naming the agent) by ``pneumo-env evaluate``, never skipped."""
    return [f"agent:{n}" for n in (DEMO_AGENTS if names is None else names)]


DEMO_SUITE = {
    "reference": ("driving_thesis", "driving_smooth"),
    "plants": ("nominal", "default"),
    "seeds": (1000, 1001, 1002),
}
"""The slice of the suite the demo runs (600 s episodes; ``--quick``: 60 s, one seed)."""


def run_comparison(out: Path, quick: bool = False) -> Path:
    """The controller/agent comparison of the README, via ``pneumo-env evaluate``."""
    from agents import catalog
    from pneumo_env.evaluation.cli import main as evaluate_main

    for name in DEMO_AGENTS:  # a missing agent stops the demo before any work, in one line
        try:
            catalog.folder(name)
        except (ValueError, FileNotFoundError) as err:
            raise UserError(f"demo agent agent:{name}: {err}") from None
    seeds = DEMO_SUITE["seeds"][:1] if quick else DEMO_SUITE["seeds"]
    argv = [
        "--policies", *COMPARISON_POLICIES, *shipped_agents(),
        "--reference", *DEMO_SUITE["reference"],
        "--plants", *DEMO_SUITE["plants"],
        "--seeds", *map(str, seeds),
        "--workers", "2",
        "--out", str(out),
    ]  # fmt: skip
    if quick:
        argv += ["--steps", "3000", "--workers", "1", "--no-progress"]
    code = evaluate_main(argv)
    if code:
        raise SystemExit(code)  # pneumo-env evaluate has printed its one-line error
    return out


def run(out: Path, quick: bool = False) -> Path:
    out.mkdir(parents=True, exist_ok=True)
    params = plant_params()
    t0 = time.perf_counter()
    plot_fill_vent(params, out / "fig5_6_fill_then_vent.png")
    table = properties_table()
    params.to_yaml(out / "config.yaml")
    lines = [
        "# Chapter-5 properties of the nominal plant (v1) and of v0",
        "",
        "Produced by `pneumo-env demo` (deterministic: no random draws).",
        "",
        table,
    ]
    lines += [
        "",
        f"Plot: `{out / 'fig5_6_fill_then_vent.png'}`; parameters: `{out / 'config.yaml'}`",
        f"Wall time: {time.perf_counter() - t0:.1f} s",
    ]
    text = "\n".join(lines) + "\n"
    write_text(out / "properties.md", text)
    print(text)
    comparison = run_comparison(out / "comparison", quick=quick)
    print(f"Comparison: {comparison / 'scoreboard.md'}, {comparison / 'report.html'}")
    print(f"Demo wall time: {time.perf_counter() - t0:.0f} s")
    return out
