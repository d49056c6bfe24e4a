"""Calibration report: JSON for machines, Markdown for people."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from pneumo_env.calibration import parameters as fp
from pneumo_env.calibration.fit import FitResult
from pneumo_env.calibration.validation import ValidationResult
from pneumo_env.errors import UserError
from pneumo_env.files import write_text
from pneumo_env.loading import read_mapping
from pneumo_env.params import PlantParams

THESIS_TABLE_4_1 = {"mean_relative_error": 0.039, "max_relative_error": 0.263}


def sidecar_plant(log_path: str | Path) -> PlantParams | None:
    """The true plant of a generated log: its sidecar ``<log>.yaml`` (None if there is none,
    or if it is not a generator sidecar).

    Raises:
        UserError: the sidecar exists but is unreadable, corrupt or holds invalid parameters.
    """
    side = Path(log_path).with_suffix(".yaml")
    if not side.is_file():
        return None
    data = read_mapping(side, "bench-log sidecar")
    if "generator" not in data or "plant" not in data:
        return None
    try:
        return PlantParams.from_dict(data["plant"])
    except UserError as exc:
        raise UserError(f"{side}: {exc}") from None


def truth_values(true: PlantParams, names: list[str]) -> dict[str, float]:
    """The true values of the fit parameters ``names`` (and A_p/x_0² if both are fitted)."""
    vals = fp.base_values(true, fp.resolve(names))
    out = dict(zip(names, map(float, vals), strict=True))
    for a, x in (("pole_area_m2", "air_gap_m"),):
        if a in out and x in out:
            out[f"{a}/{x}^2"] = out[a] / out[x] ** 2
    return out


def truth_from_sidecar(log_path: Path, fit: FitResult) -> dict[str, float] | None:
    """True values of the fitted parameters if ``log_path`` has a generator sidecar YAML."""
    true = sidecar_plant(log_path)
    return None if true is None else truth_values(true, fit.names)


def report_dict(
    fit: FitResult,
    validation: ValidationResult | None = None,
    calibration_errors: ValidationResult | None = None,
    meta: dict[str, Any] | None = None,
    truth: dict[str, float] | None = None,
    reference_errors: dict[str, ValidationResult] | None = None,
) -> dict[str, Any]:
    """Everything the report says, as plain JSON-able data.

    ``truth`` (synthetic logs only) holds the true fitted values; ``reference_errors`` the
    validation errors of other parameter sets, e.g. the base values before the fit and,
    for synthetic logs, the true plant (the noise floor).
    """
    return {
        "reference_errors": {k: v.as_dict() for k, v in (reference_errors or {}).items()},
        "truth": truth,
        "meta": meta or {},
        "converged": fit.converged,
        "identifiable": fit.identifiable,
        "identifiability": fit.identifiability,
        "status": fit.status,
        "message": fit.message,
        "cost_V_N_m2": fit.cost,
        "sigma_m": fit.sigma2**0.5,
        "n_residuals": fit.n_residuals,
        "nfev_best_start": fit.nfev,
        "at_bound": fit.at_bound,
        "parameters": fit.table(),
        "derived": fit.derived(),
        "correlation": {"names": fit.names, "matrix": fit.correlation.tolist()},
        "starts": fit.starts,
        "calibration_errors": calibration_errors.as_dict() if calibration_errors else None,
        "validation_errors": validation.as_dict() if validation else None,
        "thesis_table_4_1": THESIS_TABLE_4_1,
    }


def _fmt(v: float) -> str:
    return f"{v:.5g}"


def markdown(rep: dict[str, Any]) -> str:
    """The report as Markdown."""
    ok = "converged" if rep["converged"] else "**NOT CONVERGED** (no parameter file written)"
    lines = ["# Calibration report", "", f"Fit {ok}: status {rep['status']}, {rep['message']}"]
    if not rep.get("identifiable", True):
        lines += [
            "",
            f"**NOT IDENTIFIABLE** (no parameter file written): {rep['identifiability']}",
            "",
        ]
    lines += [
        f"V_N = {rep['cost_V_N_m2']:.4g} m², σ = {rep['sigma_m'] * 1e3:.4g} mm over "
        f"N = {rep['n_residuals']} residuals; starts: "
        + ", ".join(f"{s['cost']:.3g} (status {s['status']})" for s in rep["starts"]),
    ]
    for k, v in rep["meta"].items():
        lines.append(f"- {k}: `{v}`")
    if rep["at_bound"]:
        lines.append(f"- at a bound: {', '.join(rep['at_bound'])}")
    truth = rep.get("truth")
    head = "| parameter | base | fitted | ± std | rel. std |"
    rule = "|---|---|---|---|---|"
    if truth:
        head, rule = head + " truth (sidecar) | error |", rule + "---|---|"
    lines += ["", head, rule]
    for r in rep["parameters"] + rep["derived"]:
        base = _fmt(r["base"]) if "base" in r else "-"
        row = (
            f"| `{r['name']}` | {base} | {_fmt(r['fitted'])} | {_fmt(r['std'])} | "
            f"{r['rel_std']:.2%} |"
        )
        if truth and r["name"] in truth:
            t = truth[r["name"]]
            row += f" {_fmt(t)} | {r['fitted'] / t - 1:+.2%} |"
        elif truth:
            row += " - | - |"
        lines.append(row)
    names = rep["correlation"]["names"]
    lines += [
        "",
        "Correlation of the fitted log-factors (|ρ| → 1: not separately identifiable):",
        "",
        "| | " + " | ".join(f"`{n}`" for n in names) + " |",
        "|---" * (len(names) + 1) + "|",
    ]
    for n, row in zip(names, rep["correlation"]["matrix"], strict=True):
        lines.append(f"| `{n}` | " + " | ".join(f"{v:+.3f}" for v in row) + " |")
    lines += ["", "| relative error | (4.1) mean | (4.2) max |", "|---|---|---|"]
    t = rep["thesis_table_4_1"]
    lines.append(
        f"| thesis, Table 4.1 | {t['mean_relative_error']:.1%} | {t['max_relative_error']:.1%} |"
    )
    for key, label in (
        ("calibration_errors", "this fit, calibration log"),
        ("validation_errors", "this fit, validation log"),
    ):
        e = rep[key]
        if e:
            lines.append(
                f"| {label} | {e['mean_relative_error']:.2%} | {e['max_relative_error']:.2%} |"
            )
    for label, e in rep.get("reference_errors", {}).items():
        lines.append(
            f"| {label} | {e['mean_relative_error']:.2%} | {e['max_relative_error']:.2%} |"
        )
    return "\n".join(lines) + "\n"


def write_report(rep: dict[str, Any], stem: Path) -> tuple[Path, Path]:
    """Write ``stem.report.json`` and ``stem.report.md`` (atomically)."""
    js, md = report_paths(stem)
    write_text(js, json.dumps(rep, indent=2) + "\n")
    write_text(md, markdown(rep))
    return js, md


def report_paths(stem: Path) -> tuple[Path, Path]:
    """``stem.report.json`` and ``stem.report.md``."""
    return Path(f"{stem}.report.json"), Path(f"{stem}.report.md")
