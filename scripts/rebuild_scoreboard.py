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


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folder", type=Path)
    p.add_argument("--add", nargs="+", type=Path, default=[], metavar="RUN")
    args = p.parse_args(argv)
    rows = read_rows(args.folder)
    run = json.loads((args.folder / "run.json").read_text())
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
        run.setdefault("added_runs", []).append(
            {k: record[k] for k in ("command", "git_revision", "wall_time_s", "cpu_s")}
        )
    candidates, baselines = default_comparison(list(dict.fromkeys(r["policy"] for r in rows)))
    periods = sum(r["steps"] for r in rows)
    commands = [run["command"]] + [a["command"] for a in run.get("added_runs", [])]
    wall = run["wall_time_s"] + sum(a["wall_time_s"] for a in run.get("added_runs", []))
    meta = (" + ".join(f"`{c}`" for c in commands) + f" — {len(rows)} episodes, {periods:,} "
            f"PWM periods, plant {run['plant_version']}, {wall:.0f} s wall (report rebuilt "
            "from rows.csv by scripts/rebuild_scoreboard.py)")  # fmt: skip
    paths = write_report(rows, args.folder, candidates=candidates, baselines=baselines, meta=meta)
    if args.add:
        (args.folder / "run.json").write_text(json.dumps(run, indent=2, default=str) + "\n")
    print(f"rebuilt {len(paths)} files in {args.folder}")


if __name__ == "__main__":
    main()
