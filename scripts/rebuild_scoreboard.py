"""Rebuild a suite folder's tables, paired comparisons, charts and report from its rows.csv.

Usage: ``python scripts/rebuild_scoreboard.py docs/scoreboard``

For a changed chart or table layout without re-running the episodes: reads ``rows.csv``
(numbers, booleans and NaN restored) and ``run.json`` (the command, for the report's header)
and writes what ``pneumo-env evaluate`` writes, with the same default candidates (agents and
tables) and baselines (the controllers). The rows are the run's; ``rows.csv`` is rewritten
byte for byte the same.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
from pathlib import Path

from pneumo_env.evaluation.scoreboard import LEARNED_PREFIXES, write_report


def parse(value: str):
    if value in ("True", "False"):
        return value == "True"
    for kind in (int, float):
        try:
            return kind(value)
        except ValueError:
            pass
    return value


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folder", type=Path)
    args = p.parse_args(argv)
    with open(args.folder / "rows.csv", newline="") as fh:
        rows = [{k: parse(v) for k, v in r.items()} for r in csv.DictReader(fh)]
    run = json.loads((args.folder / "run.json").read_text())
    policies = list(dict.fromkeys(r["policy"] for r in rows))
    candidates = [q for q in policies if q.startswith(LEARNED_PREFIXES)]
    baselines = [q for q in policies if q not in candidates]
    periods = sum(r["steps"] for r in rows)
    meta = (f"`{run['command']}` — {len(rows)} episodes, {periods:,} PWM periods, plant "
            f"{run['plant_version']}, {run['wall_time_s']:.0f} s wall (report rebuilt from "
            "rows.csv by scripts/rebuild_scoreboard.py)")  # fmt: skip
    assert all(isinstance(r["seed"], int) and not math.isnan(r["steps"]) for r in rows)
    paths = write_report(rows, args.folder, candidates=candidates, baselines=baselines, meta=meta)
    print(f"rebuilt {len(paths)} files in {args.folder}")


if __name__ == "__main__":
    main()
