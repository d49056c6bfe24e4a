"""Tables in the layout of thesis Tables 6.1-6.3, every policy side by side (Markdown, CSV)."""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Any

import numpy as np

from pneumo_env.files import atomic_write

THESIS_ROWS = (
    {"policy": "thesis PID (simulation)", "mean_rel_error_pct": 2.04,
     "mean_rel_error_0-40s_pct": 2.22, "mean_rel_error_1260-1360s_pct": 5.01,
     "openings_supply": 8318, "openings_exhaust": 5734, "openings_total": 14052},
    {"policy": "thesis fuzzy-I (simulation)", "mean_rel_error_pct": 2.03,
     "mean_rel_error_0-40s_pct": 2.10, "mean_rel_error_1260-1360s_pct": 1.73,
     "openings_supply": 8240, "openings_exhaust": 7032, "openings_total": 15272},
)  # fmt: skip
"""Tables 6.1-6.3 of the thesis (their measured-reference cycle, not our synthetic one)."""

CYCLE_COLUMNS = (
    ("mean_rel_error_pct", "mean rel. error (4.1) [%]"),
    ("mean_rel_error_0-40s_pct", "0-40 s [%]"),
    ("mean_rel_error_1260-1360s_pct", "1260-1360 s [%]"),
    ("max_rel_error_pct", "max rel. error (4.2) [%]"),
    ("rms_error_pct", "RMS error [% stroke]"),
    ("openings_supply", "openings supply"),
    ("openings_exhaust", "openings exhaust"),
    ("openings_total", "openings Σ"),
)
STEP_COLUMNS = (
    ("settling_time_s", "settling time [s]"),
    ("overshoot", "overshoot [-]"),
    ("steady_state_error", "steady-state error [stroke]"),
    ("openings_total", "openings"),
)


def aggregate(rows: list[dict[str, Any]], keys: tuple[str, ...]) -> list[dict[str, Any]]:
    """Mean and std over the rows of each policy (e.g. over seeds), in first-seen order."""
    out: dict[str, dict[str, Any]] = {}
    groups: dict[str, list[dict[str, Any]]] = {}
    for row in rows:
        groups.setdefault(row["policy"], []).append(row)
    for name, group in groups.items():
        agg: dict[str, Any] = {"policy": name, "runs": len(group)}
        for key in keys:
            values = np.array([g[key] for g in group if key in g], dtype=float)
            if values.size:
                agg[key] = float(np.mean(values))
                finite = bool(np.all(np.isfinite(values)))
                agg[f"{key}_std"] = float(np.std(values)) if values.size > 1 and finite else 0.0
        out[name] = agg
    return list(out.values())


def _fmt(value: Any, std: float | None = None) -> str:
    if isinstance(value, str):
        return value
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    if isinstance(value, float) and math.isinf(value):
        return "∞"
    big = abs(value) >= 100 or (float(value).is_integer() and abs(value) >= 10)
    text = f"{value:.0f}" if big else f"{value:.3g}"
    if std:
        text += f" ± {std:.0f}" if std >= 100 else f" ± {std:.2g}"
    return text


def markdown_table(
    rows: list[dict[str, Any]], columns: tuple[tuple[str, str], ...], first: str = "policy"
) -> str:
    """A Markdown table; a ``<key>_std`` entry is printed as ``mean ± std``."""
    head = f"| {first} | " + " | ".join(label for _, label in columns) + " |"
    rule = "|---" * (len(columns) + 1) + "|"
    lines = [head, rule]
    for row in rows:
        cells = [_fmt(row.get(key), row.get(f"{key}_std")) for key, _ in columns]
        lines.append(f"| {row.get(first, '')} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def write_csv(rows: list[dict[str, Any]], path: str | Path) -> None:
    """All keys of all rows as columns."""
    keys: list[str] = []
    for row in rows:
        keys += [k for k in row if k not in keys]
    with atomic_write(path, newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=keys)
        writer.writeheader()
        writer.writerows(rows)
