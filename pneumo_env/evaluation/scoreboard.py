"""The scoreboard: suite rows to tables, paired comparisons, Pareto charts and one HTML report.

Input: the rows of :func:`pneumo_env.evaluation.suite.run_jobs` (one per policy × reference ×
plant set × seed). Output (:func:`write_report`):

* ``rows.csv`` — every row, every metric (docs/metrics.md);
* ``summary.csv`` / ``scoreboard.md`` — per reference × plant set × policy: the mean and the
  95 % Student-t confidence interval over the seeds of the headline metrics; a row whose
  seeds all give the same value shows no spread;
* ``paired.csv`` / the paired section of ``scoreboard.md`` — each candidate against each
  baseline on the same seeds: mean difference with its 95 % CI and win/tie/loss counts, for
  the error and for the openings; "both" when the candidate is better on both with intervals
  that exclude zero;
* ``pareto_<reference>.png`` — mean error against openings per minute, one point per policy
  (averaged over the plant sets), the non-dominated ones joined: the reward trades one against
  the other, and a single table hides it;
* ``report.html`` — all of it in one self-contained file (the charts embedded).

Headline metrics: ``mean_abs_error_pct`` (mean |r − x| in % of stroke: independent of the
reference's maximum, unlike (4.1)), ``openings_per_min`` (both valves), ``rms_error_pct``,
``mean_rel_error_pct`` ((4.1) as the thesis defines it), ``chatter_per_s`` and
``end_stop_time_fraction``. Episodes whose plant the feasibility analysis marks infeasible
are counted in the ``infeasible`` column (the default plant sets redraw them, so it is 0).
"""

from __future__ import annotations

import base64
import csv
import html
import math
from collections import defaultdict
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from pneumo_env.evaluation.stats import format_mean_ci, format_paired, mean_ci, paired_comparison

ERROR = "mean_abs_error_pct"
OPENINGS = "openings_per_min"
HEADLINE = (
    (ERROR, "mean abs. error [% stroke]"),
    (OPENINGS, "openings / min"),
    ("rms_error_pct", "RMS error [% stroke]"),
    ("mean_rel_error_pct", "(4.1) [%]"),
    ("chatter_per_s", "chatter [1/s]"),
    ("end_stop_time_fraction", "end stop, ref. away [-]"),
)


def _group(rows: Sequence[dict[str, Any]], keys: tuple[str, ...]) -> dict[tuple, list[dict]]:
    groups: dict[tuple, list[dict]] = defaultdict(list)
    for r in rows:
        groups[tuple(r[k] for k in keys)].append(r)
    return groups


def ordered(values: Sequence[Any]) -> list[Any]:
    """Unique values in first-seen order."""
    return list(dict.fromkeys(values))


def summarize_rows(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per (reference, plant set, policy): mean, CI half-width and n per metric."""
    out = []
    for (ref, plant, policy), group in _group(rows, ("reference", "plant_set", "policy")).items():
        row: dict[str, Any] = {
            "reference": ref,
            "plant_set": plant,
            "policy": policy,
            "seeds": len(group),
            "infeasible": sum(not r["feasible"] for r in group),
        }
        for key, _ in HEADLINE:
            ci = mean_ci([r[key] for r in group])
            row[key] = ci.mean
            row[f"{key}_ci"] = ci.half_width
        out.append(row)
    return out


def paired_rows(
    rows: Sequence[dict[str, Any]], candidates: Sequence[str], baselines: Sequence[str]
) -> list[dict[str, Any]]:
    """Each candidate against each baseline per (reference, plant set), on the same seeds."""
    by = _group(rows, ("reference", "plant_set", "policy"))
    out = []
    refs = ordered([r["reference"] for r in rows])
    plants = ordered([r["plant_set"] for r in rows])
    for cand in candidates:
        for base in baselines:
            if base == cand:
                continue
            for ref in refs:
                for plant in plants:
                    a, b = by.get((ref, plant, cand)), by.get((ref, plant, base))
                    if not a or not b:
                        continue
                    row: dict[str, Any] = {
                        "candidate": cand,
                        "baseline": base,
                        "reference": ref,
                        "plant_set": plant,
                    }
                    better = []
                    for key in (ERROR, OPENINGS):
                        pc = paired_comparison(
                            {r["seed"]: r[key] for r in a}, {r["seed"]: r[key] for r in b}
                        )
                        row[f"{key}_diff"] = pc.difference.mean
                        row[f"{key}_diff_ci"] = pc.difference.half_width
                        row[f"{key}_wins"] = pc.wins
                        row[f"{key}_ties"] = pc.ties
                        row[f"{key}_losses"] = pc.losses
                        row[f"{key}_text"] = format_paired(pc)
                        better.append(pc.significant and pc.difference.mean < 0.0)
                    row["seeds"] = pc.n
                    row["better_on_both"] = all(better)
                    out.append(row)
    return out


def pareto_front(points: dict[str, tuple[float, float]]) -> list[str]:
    """Names of the non-dominated points (lower is better on both), sorted by the x value."""
    front = []
    for name, (x, y) in points.items():
        dominated = any(
            (x2 <= x and y2 <= y) and (x2 < x or y2 < y)
            for n2, (x2, y2) in points.items()
            if n2 != name
        )
        if not dominated and math.isfinite(x) and math.isfinite(y):
            front.append(name)
    return sorted(front, key=lambda n: points[n][0])


def pareto_points(summary: Sequence[dict[str, Any]], reference: str) -> dict[str, tuple]:
    """(openings per minute, mean error) of each policy on ``reference``, averaged over the
    plant sets."""
    pts: dict[str, list[tuple[float, float]]] = defaultdict(list)
    for r in summary:
        if r["reference"] == reference:
            pts[r["policy"]].append((r[OPENINGS], r[ERROR]))
    return {p: (float(np.mean([a for a, _ in v])), float(np.mean([b for _, b in v])))
            for p, v in pts.items()}  # fmt: skip


LEARNED_PREFIXES = ("agent:", "table:")
"""Policy names of trained agents and of tables distilled from them; the rest are controllers."""


def default_comparison(policies: Sequence[str]) -> tuple[list[str], list[str]]:
    """The default paired comparison: (candidates, baselines) = (the learned policies, the
    rest), each in the given order."""
    candidates = [p for p in policies if p.startswith(LEARNED_PREFIXES)]
    return candidates, [p for p in policies if p not in candidates]


def plot_pareto(summary: Sequence[dict[str, Any]], reference: str, path: Path) -> Path:
    """The Pareto chart of ``reference`` as PNG.

    Each policy is a numbered marker (controllers: blue squares, agents: red circles, distilled
    tables: orange triangles) with its name and values in the key beside the axes, so that
    20 close points stay legible; the error axis is logarithmic when the errors span more than
    a factor 4."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    pts = pareto_points(summary, reference)
    front = pareto_front(pts)
    fig, (ax, key) = plt.subplots(1, 2, figsize=(10.5, 5.0), width_ratios=(1.55, 1.0))
    style = {"agent:": ("o", "tab:red"), "table:": ("^", "tab:orange")}
    lines = []
    for i, (name, (x, y)) in enumerate(pts.items(), start=1):
        marker, color = next((v for k, v in style.items() if name.startswith(k)),
                             ("s", "tab:blue"))  # fmt: skip
        on_front = name in front
        ax.scatter([x], [y], marker=marker, s=42, color=color, zorder=3,
                   edgecolors="k" if on_front else "none", linewidths=0.8)  # fmt: skip
        ax.annotate(str(i), (x, y), textcoords="offset points", xytext=(4, 3), fontsize=7)
        label = name.removeprefix("agent:").removeprefix("runs/")
        lines.append(f"{i:>2} {'*' if on_front else ' '} {label}  {y:.3f} / {x:.0f}")
    ys = [y for _, y in pts.values() if math.isfinite(y) and y > 0]
    if ys and max(ys) > 4.0 * min(ys):
        ax.set_yscale("log")
        plain = matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}")
        ax.yaxis.set_major_formatter(plain)
        ax.yaxis.set_minor_formatter(plain)
        ax.tick_params(axis="y", which="minor", labelsize=7)
    if len(front) > 1:
        ax.plot([pts[n][0] for n in front], [pts[n][1] for n in front], "k--", lw=0.8,
                label="Pareto front (* in the key)")  # fmt: skip
        ax.legend(fontsize=7, loc="upper right")
    ax.set_xlabel("valve openings per minute (both valves)")
    ax.set_ylabel("mean |error| [% of stroke]")
    ax.set_title(f"{reference}: error against valve wear (mean over plant sets and seeds)",
                 fontsize=9)  # fmt: skip
    ax.grid(alpha=0.3, which="both")
    key.axis("off")
    key.text(0.0, 1.0, "policy  error [% stroke] / openings per min\n" + "\n".join(lines),
             va="top", ha="left", family="monospace", fontsize=6.5,
             transform=key.transAxes)  # fmt: skip
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _cell(r: dict[str, Any], key: str) -> str:
    from pneumo_env.evaluation.stats import MeanCI

    return format_mean_ci(MeanCI(r[key], r[f"{key}_ci"], math.nan, r["seeds"]))


def summary_markdown(summary: Sequence[dict[str, Any]]) -> str:
    """One table per reference: rows plant set × policy, the headline metrics with CIs."""
    lines = []
    for ref in ordered([r["reference"] for r in summary]):
        lines += [f"### {ref}", ""]
        lines.append(
            "| plant set | policy | seeds | "
            + " | ".join(t for _, t in HEADLINE)
            + " | infeasible |"
        )
        lines.append("|---|---|---|" + "---|" * (len(HEADLINE) + 1))
        for r in summary:
            if r["reference"] != ref:
                continue
            cells = " | ".join(_cell(r, k) for k, _ in HEADLINE)
            lines.append(
                f"| {r['plant_set']} | {r['policy']} | {r['seeds']} | {cells} | {r['infeasible']} |"
            )
        lines.append("")
    return "\n".join(lines)


def paired_markdown(paired: Sequence[dict[str, Any]]) -> str:
    """Candidate − baseline per reference × plant set (negative = candidate better)."""
    if not paired:
        return "(no candidate/baseline pairs)\n"
    lines = [
        "| candidate | baseline | reference | plant set | Δ error [% stroke], W/T/L "
        "| Δ openings/min, W/T/L | better on both |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in paired:
        lines.append(
            f"| {r['candidate']} | {r['baseline']} | {r['reference']} | {r['plant_set']} | "
            f"{r[ERROR + '_text']} | {r[OPENINGS + '_text']} | "
            f"{'**yes**' if r['better_on_both'] else 'no'} |"
        )
    return "\n".join(lines) + "\n"


def _write_csv(rows: Sequence[dict[str, Any]], path: Path) -> None:
    keys = ordered([k for r in rows for k in r])
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)


def _md_table_to_html(md: str) -> str:
    """The Markdown tables and headings of this module as HTML."""
    out, in_table = [], False
    for line in md.splitlines():
        if line.startswith("### "):
            out.append(f"<h3>{html.escape(line[4:])}</h3>")
        elif line.startswith("|---"):
            continue
        elif line.startswith("|"):
            cells = [c.strip() for c in line.strip("|").split("|")]
            if not in_table:
                out.append(
                    "<table><tr>" + "".join(f"<th>{html.escape(c)}</th>" for c in cells) + "</tr>"
                )
                in_table = True
            else:
                row = "".join(
                    f"<td>{'<b>yes</b>' if c == '**yes**' else html.escape(c)}</td>" for c in cells
                )
                out.append(f"<tr>{row}</tr>")
        else:
            if in_table:
                out.append("</table>")
                in_table = False
            if line.strip():
                out.append(f"<p>{html.escape(line)}</p>")
    if in_table:
        out.append("</table>")
    return "\n".join(out)


_STYLE = """body{font-family:sans-serif;margin:2em;max-width:1400px}
table{border-collapse:collapse;margin:0.5em 0 1.5em;font-size:12px}
td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}th{background:#eee}
td:nth-child(-n+2){text-align:left}img{max-width:640px;margin:0.5em 1em 0.5em 0}"""
_CHECK = """window.addEventListener('load',function(){var im=document.images,ok=0;
for(var i=0;i<im.length;i++){if(im[i].complete&&im[i].naturalWidth>0){ok++;}}
document.title='report loaded: '+ok+'/'+im.length+' charts';
document.body.setAttribute('data-charts-ok',ok);
document.body.setAttribute('data-charts',im.length);});"""


def write_html(path: Path, title: str, sections: Sequence[tuple[str, str]], charts: Sequence[Path],
               meta: str) -> Path:  # fmt: skip
    """One self-contained HTML file: the charts inlined as data URIs, no external resource."""
    imgs = []
    for chart in charts:
        data = base64.b64encode(Path(chart).read_bytes()).decode("ascii")
        imgs.append(f'<img alt="{html.escape(chart.stem)}" src="data:image/png;base64,{data}">')
    body = [
        f"<h1>{html.escape(title)}</h1>",
        f"<p>{html.escape(meta)}</p>",
        "<h2>Pareto charts</h2>",
        "<div>" + "".join(imgs) + "</div>",
    ]
    for heading, md in sections:
        body += [f"<h2>{html.escape(heading)}</h2>", _md_table_to_html(md)]
    text = (
        "<!DOCTYPE html>\n<html><head><meta charset='utf-8'>"
        f"<title>{html.escape(title)}</title><style>{_STYLE}</style>"
        f"<script>{_CHECK}</script></head><body>\n" + "\n".join(body) + "\n</body></html>\n"
    )
    path.write_text(text, encoding="utf-8")
    return path


def write_report(
    rows: Sequence[dict[str, Any]],
    out: str | Path,
    *,
    candidates: Sequence[str] = (),
    baselines: Sequence[str] = (),
    title: str = "pneumo-env benchmark suite",
    meta: str = "",
) -> dict[str, Path]:
    """Write every output of the module docstring under ``out``; returns their paths."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    summary = summarize_rows(rows)
    paired = paired_rows(rows, candidates, baselines)
    paths = {"rows": out / "rows.csv", "summary": out / "summary.csv"}
    _write_csv(rows, paths["rows"])
    _write_csv(summary, paths["summary"])
    if paired:
        paths["paired"] = out / "paired.csv"
        _write_csv(paired, paths["paired"])
    charts = [
        plot_pareto(summary, ref, out / f"pareto_{ref}.png")
        for ref in ordered([r["reference"] for r in summary])
    ]
    summary_md = summary_markdown(summary)
    paired_md = paired_markdown(paired)
    md = [f"# {title}", "", meta, "", "## Pareto charts", ""]
    md += [f"![{c.stem}]({c.name})" for c in charts]
    md += ["", "## Every reference × plant set (mean ± 95 % CI over seeds)", "", summary_md]
    if paired:
        md += ["## Paired comparisons (candidate − baseline, same seeds)", "", paired_md]
    paths["markdown"] = out / "scoreboard.md"
    paths["markdown"].write_text("\n".join(md) + "\n", encoding="utf-8")
    sections = [("Every reference × plant set (mean ± 95 % CI over seeds)", summary_md)]
    if paired:
        sections.append(("Paired comparisons (candidate − baseline, same seeds)", paired_md))
    paths["html"] = write_html(out / "report.html", title, sections, charts, meta)
    for i, c in enumerate(charts):
        paths[f"chart_{i}"] = c
    return paths
