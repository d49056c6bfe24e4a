"""Rebuild a suite folder's tables, paired comparisons, charts and report from its rows.csv.

Usage: ``python scripts/rebuild_scoreboard.py docs/scoreboard [--add OTHER_RUN ...]``

For a changed chart or table layout without re-running the episodes: reads ``rows.csv``
(numbers, booleans and NaN restored) and ``run.json`` (the command, for the report's header)
and writes what ``pneumo-env evaluate`` writes, with the same default candidates (agents and
tables) and baselines (the controllers). The rows are the run's; ``rows.csv`` is rewritten
byte for byte the same.

``--add`` merges the rows of other ``pneumo-env evaluate`` folders (new policies on the same
references, plant sets, seeds and steps: a row depends on nothing else, so this equals one run
with every policy). Their commands are recorded in ``run.json`` under ``added_runs``. A policy
already present, or a different episode set, is refused.

``--add-seeds`` merges more seeds instead: the rows of another folder for the same policies on
the same references, plant sets and steps but other seeds (e.g. TEST seeds 1010-1039 beside
the scoreboard's 1000-1009, for more power per cell). Only the other folder's rows of this
folder's policies are taken (its other policies are ignored, and counted); a policy missing there,
a seed both folders ran, or another set of cells is refused. Each policy then has the union of
the seeds; the paired comparisons pair on (plant set, seed) as before.
"""

from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

from pneumo_env.evaluation.scoreboard import default_comparison, write_report


def parse(value: str):
    if value in ("True", "False"):
        return value == "True"
    for kind in (int, float):
        try:
            return kind(value)
        except ValueError:
            pass
    return value


def read_rows(folder: Path) -> list[dict]:
    with open(folder / "rows.csv", newline="") as fh:
        return [{k: parse(v) for k, v in r.items()} for r in csv.DictReader(fh)]


def episodes(rows: list[dict]) -> set[tuple]:
    return {(r["reference"], r["plant_set"], r["seed"], r["steps"], r["plant_version"])
            for r in rows}  # fmt: skip


def cells(rows: list[dict]) -> set[tuple]:
    return {(r["reference"], r["plant_set"], r["steps"], r["plant_version"]) for r in rows}


def add_seeds(rows: list[dict], other: Path, folder: Path) -> list[dict]:
    """The rows of ``other`` for the policies of ``rows``, checked to be the same cells on
    disjoint seeds (see the module docstring)."""
    extra = read_rows(other)
    mine = list(dict.fromkeys(r["policy"] for r in rows))
    theirs = set(r["policy"] for r in extra)
    missing = [pol for pol in mine if pol not in theirs]
    if missing:
        raise SystemExit(f"--add-seeds {other}: no rows there for {missing}")
    ignored = sorted(theirs - set(mine))
    if ignored:
        print(f"--add-seeds {other}: {len(ignored)} policies not in {folder} ignored")
    extra = [r for r in extra if r["policy"] in mine]
    for pol in mine:
        a = [r for r in rows if r["policy"] == pol]
        b = [r for r in extra if r["policy"] == pol]
        if cells(a) != cells(b):
            raise SystemExit(f"--add-seeds {other}: {pol} ran other cells than in {folder}")
        shared = {r["seed"] for r in a} & {r["seed"] for r in b}
        if shared:
            raise SystemExit(f"--add-seeds {other}: {pol} seeds {sorted(shared)} in both")
    return extra


def _record(other: Path) -> dict:
    record = json.loads((other / "run.json").read_text())
    return {k: record[k] for k in ("command", "git_revision", "wall_time_s", "cpu_s")}


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folder", type=Path)
    p.add_argument("--add", nargs="+", type=Path, default=[], metavar="RUN")
    p.add_argument("--add-seeds", nargs="+", type=Path, default=[], metavar="RUN")
    args = p.parse_args(argv)
    rows = read_rows(args.folder)
    run = json.loads((args.folder / "run.json").read_text())
    for other in args.add_seeds:
        rows += add_seeds(rows, other, args.folder)
        run.setdefault("added_seeds", []).append(_record(other))
    if args.add_seeds:  # the suite's order: policy, reference, plant set, seed
        order = {k: {v: i for i, v in enumerate(dict.fromkeys(r[k] for r in rows))}
                 for k in ("policy", "reference", "plant_set")}  # fmt: skip
        rows.sort(key=lambda r: (*(order[k][r[k]] for k in order), r["seed"]))
    for other in args.add:
        extra = read_rows(other)
        clash = {r["policy"] for r in extra} & {r["policy"] for r in rows}
        if clash:
            raise SystemExit(f"--add {other}: policies already in {args.folder}: {sorted(clash)}")
        for pol in dict.fromkeys(r["policy"] for r in extra):
            mine = [r for r in extra if r["policy"] == pol]
            if episodes(mine) != episodes([r for r in rows if r["policy"] == rows[0]["policy"]]):
                raise SystemExit(f"--add {other}: {pol} ran other episodes than {args.folder}")
        rows += extra
        record = json.loads((other / "run.json").read_text())
        run.setdefault("policies", {}).update(record.get("policies", {}))
        run.setdefault("added_runs", []).append(_record(other))
    candidates, baselines = default_comparison(list(dict.fromkeys(r["policy"] for r in rows)))
    periods = sum(r["steps"] for r in rows)
    commands = [run["command"]] + [a["command"] for a in run.get("added_runs", [])]
    wall = run["wall_time_s"] + sum(a["wall_time_s"] for a in run.get("added_runs", []))
    meta = (" + ".join(f"`{c}`" for c in commands) + f" — {len(rows)} episodes, {periods:,} "
            f"PWM periods, plant {run['plant_version']}, {wall:.0f} s wall (report rebuilt "
            "from rows.csv by scripts/rebuild_scoreboard.py)")  # fmt: skip
    for a in run.get("added_seeds", []):  # its wall time covers policies not taken
        meta += f"; with the seeds of `{a['command']}`"
    paths = write_report(rows, args.folder, candidates=candidates, baselines=baselines, meta=meta)
    if args.add or args.add_seeds:
        (args.folder / "run.json").write_text(json.dumps(run, indent=2, default=str) + "\n")
    print(f"rebuilt {len(paths)} files in {args.folder}")


if __name__ == "__main__":
    main()
