"""Choose one of a run's checkpoints on a TRAIN-side held-out suite, by the goal's own count.

Usage::

    python scripts/select_checkpoint.py docs/selection_train/<run> \
        --add docs/selection_train/controllers [--json docs/selection_train/<run>/selection.json]

Reads ``rows.csv`` of a suite folder whose learned policies (``agent:``/``table:``) are the
candidates (e.g. ``agent:runs/x/checkpoints/step_150000.zip`` ... ``agent:runs/x``) and whose
other policies, with those of the ``--add`` folders (the same seeds), are the controllers.
For each candidate, over the family × plant-set cells: the cells where it is better on both
metrics than every controller in the mean paired difference (the count more seeds could
turn into the goal's; :func:`goal_check.goal_cells` with ``significant=False``), the families
better on both in the mean (all plant sets pooled, :func:`goal_check.goal_families`), and its
suite-mean error and openings per minute. The chosen candidate has the most cells; ties go to
the most families, then to the lower suite-mean error.

Meant for TRAIN seeds (e.g. 30000-30004, not the trainer's eval seeds): a choice made on the
validation or TEST seeds would spend the set it is later judged on.

``--judge FOLDER`` (repeatable; the folders' rows are joined) scores the same candidates on
another suite (the validation seeds, with controllers there) after the choice, and prints the
rank correlation (Spearman) of the candidates between the two sets by suite-mean error and by
the cell count: whether the selection set's order is the judge's order. It changes no choice.
``--controllers-from FOLDER`` joins only the controllers' rows of a folder (its agents are not
candidates). Rows of an episode found in two folders must agree, and count once.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
from goal_check import _read, goal_cells, goal_families, numeric_rows  # scripts/ is sys.path[0]
from scipy import stats as scipy_stats

from pneumo_env.evaluation.scoreboard import ERROR, OPENINGS, paired_rows
from pneumo_env.evaluation.scoreboard import LEARNED_PREFIXES as LEARNED
from pneumo_env.evaluation.stats import mean_ci


def score(rows: list[dict], candidates: list[str], controllers: list[str]) -> list[dict]:
    """One dict per candidate (in the order given): ``cells`` and ``families`` better on both
    than every controller in the mean, ``error`` and ``openings`` suite means, ``episodes``.
    ``rows`` have numeric metrics and integer seeds."""
    out = []
    for c in candidates:
        paired = paired_rows(rows, [c], controllers)
        cells = goal_cells(paired, c, controllers, significant=False)
        fams = goal_families(rows, c, controllers, significant=False)
        mine = [r for r in rows if r["policy"] == c]
        out.append(
            {
                "policy": c,
                "cells": int(sum(sum(v.values()) for v in cells.values())),
                "n_cells": int(sum(len(v) for v in cells.values())),
                "families": int(sum(fams.values())),
                "error": float(np.mean([r[ERROR] for r in mine])),
                "openings": float(np.mean([r[OPENINGS] for r in mine])),
                "episodes": len(mine),
            }
        )
    return out


def choose(scores: list[dict]) -> dict:
    """The candidate with the most cells, then the most families, then the least error."""
    return min(scores, key=lambda s: (-s["cells"], -s["families"], s["error"]))


def joined_rows(folders: list[Path]) -> list[dict]:
    """The rows of several suite folders, numeric; an episode (policy, reference, plant set,
    seed) present twice must have the same metrics, and is kept once."""
    try:
        return joined_rows_of([numeric_rows(_read(f / "rows.csv")) for f in folders])
    except ValueError as e:
        raise SystemExit(f"{e} between the folders {folders}") from None


def joined_rows_of(row_lists: list[list[dict]]) -> list[dict]:
    """:func:`joined_rows` of numeric row lists; a ValueError names an episode that differs."""
    seen: dict = {}
    for rows in row_lists:
        for r in rows:
            key = (r["policy"], r["reference"], r["plant_set"], r["seed"])
            if key in seen and (seen[key][ERROR], seen[key][OPENINGS]) != (r[ERROR], r[OPENINGS]):
                raise ValueError(f"episode {key} differs")
            seen.setdefault(key, r)
    return list(seen.values())


def rank_agreement(chosen_on: list[dict], judged_on: list[dict]) -> dict:
    """Spearman's rho (and its two-sided p) of the candidates between two score lists of the
    same candidates: by suite-mean error and by the cell count."""
    by = {s["policy"]: s for s in judged_on}
    out = {}
    for key in ("error", "cells"):
        a = [s[key] for s in chosen_on]
        b = [by[s["policy"]][key] for s in chosen_on]
        rho, pval = scipy_stats.spearmanr(a, b)
        out[key] = {"rho": float(rho), "p": float(pval)}
    return out


def chosen_against(rows: list[dict], chosen: str, candidates: list[str]) -> dict:
    """The chosen candidate minus each other candidate, and minus the candidates' mean (all of
    them, the chosen included), paired by episode (reference, plant set, seed) over the
    episodes every candidate has: {name: {metric: (mean, 95 % half-width)}}."""
    by: dict = {}
    for r in rows:
        if r["policy"] in candidates:
            by.setdefault((r["reference"], r["plant_set"], r["seed"]), {})[r["policy"]] = r
    episodes = [e for e in by.values() if len(e) == len(candidates)]
    out: dict = {}
    for other in [*(c for c in candidates if c != chosen), "mean of the candidates"]:
        out[other] = {}
        for key, metric in (("error", ERROR), ("openings", OPENINGS)):
            mine = np.array([e[chosen][metric] for e in episodes])
            if other in candidates:
                theirs = np.array([e[other][metric] for e in episodes])
            else:
                theirs = np.array([np.mean([e[c][metric] for c in candidates]) for e in episodes])
            ci = mean_ci(mine - theirs)
            out[other][key] = (float(ci.mean), float(ci.half_width))
    return out


def _split(rows: list[dict]) -> tuple[list[str], list[str]]:
    policies = list(dict.fromkeys(r["policy"] for r in rows))
    return [q for q in policies if q.startswith(LEARNED)], [
        q for q in policies if not q.startswith(LEARNED)
    ]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folder", type=Path, help="suite folder with the candidates' rows")
    p.add_argument("--add", type=Path, action="append", default=[], metavar="FOLDER",
                   help="a suite folder with the controllers' rows on the same seeds")  # fmt: skip
    p.add_argument("--controllers-from", type=Path, action="append", default=[],
                   metavar="FOLDER", help="a suite folder whose controllers' rows join (its "
                   "agents do not: they are not candidates)")  # fmt: skip
    p.add_argument("--json", type=Path, help="write the scores and the choice here")
    p.add_argument("--judge", type=Path, action="append", default=[], metavar="FOLDER",
                   help="suite folder(s) to score the candidates on after the choice")  # fmt: skip
    args = p.parse_args()
    rows = joined_rows([args.folder, *args.add])
    if args.controllers_from:
        theirs = [
            r for r in joined_rows(args.controllers_from) if not r["policy"].startswith(LEARNED)
        ]
        rows = joined_rows_of([rows, theirs])
    candidates, controllers = _split(rows)
    if not candidates or not controllers:
        p.error(f"need candidates (agent:/table:) and controllers in the rows; found "
                f"{candidates + controllers}")  # fmt: skip
    scores = score(rows, candidates, controllers)
    best = choose(scores)
    print("| candidate | cells better on both in the mean | families | error [% stroke] "
          "| openings/min |")  # fmt: skip
    print("|---|---|---|---|---|")
    for s in scores:
        mark = " **chosen**" if s is best else ""
        print(f"| {s['policy']}{mark} | {s['cells']} / {s['n_cells']} | {s['families']} | "
              f"{s['error']:.3f} | {s['openings']:.0f} |")  # fmt: skip
    seeds = sorted({r["seed"] for r in rows})
    print(f"\nchosen: {best['policy']} ({len(controllers)} controllers, seeds {seeds})")
    record = {"controllers": controllers, "seeds": seeds, "scores": scores,
              "chosen": best["policy"]}  # fmt: skip
    if args.judge:
        jrows = joined_rows(args.judge)
        jlearned, jcontrollers = _split(jrows)
        missing = [c for c in candidates if c not in jlearned]
        if missing or sorted(jcontrollers) != sorted(controllers):
            p.error(f"the judge folders need every candidate and the same controllers; "
                    f"missing {missing}, controllers {jcontrollers}")  # fmt: skip
        judged = score(jrows, candidates, controllers)
        agree = rank_agreement(scores, judged)
        jseeds = sorted({r["seed"] for r in jrows})
        print(f"\njudged on seeds {jseeds}:\n")
        print("| candidate | selection: cells, error, openings | judge: cells, families, "
              "error, openings |")  # fmt: skip
        print("|---|---|---|")
        for s, j in zip(scores, judged, strict=True):
            mark = " **chosen**" if s is best else ""
            sel = f"{s['cells']}, {s['error']:.3f}, {s['openings']:.0f}"
            jud = f"{j['cells']}, {j['families']}, {j['error']:.3f}, {j['openings']:.0f}"
            print(f"| {s['policy']}{mark} | {sel} | {jud} |")
        for key, a in agree.items():
            print(f"Spearman rho by {key}: {a['rho']:+.2f} (p = {a['p']:.2f}, "
                  f"{len(candidates)} candidates)")  # fmt: skip
        versus = chosen_against(jrows, best["policy"], candidates)
        print("\nthe chosen minus, paired over the judge's episodes (95 % half-width):")
        for other, d in versus.items():
            print(f"  {other}: {d['error'][0]:+.3f} ± {d['error'][1]:.3f} % error, "
                  f"{d['openings'][0]:+.1f} ± {d['openings'][1]:.1f} openings/min")  # fmt: skip
        record.update(judge_seeds=jseeds, judged=judged, rank_agreement=agree, chosen_minus=versus)
    if args.json:
        args.json.write_text(json.dumps(record, indent=1))


if __name__ == "__main__":
    main()
