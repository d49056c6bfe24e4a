"""``pneumo-env thesis``: the thesis comparison — Tables 6.1-6.3 and Figures 6.12-6.15 in the
thesis's layout on the shipped 1800 s cycle, step tests and plant variants.

Example (the comparison of ``docs/controllers.md``)::

    pneumo-env thesis --policies pid fuzzy_i p_feedforward \
        --scenarios driving steps --out results/evaluation

Writes ``table.md`` (all sections), one CSV per section, PNG figures and ``run.json``
(arguments, seeds, every controller's resolved config, git revision) into ``--out``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from pneumo_env.cliutil import (
    ArgumentParser,
    cli_main,
    corrupt_file_errors,
    duration_s,
    non_negative_int,
    user_input,
)
from pneumo_env.errors import UserError
from pneumo_env.evaluation import plots, scenarios, tables
from pneumo_env.files import ensure_writable_dir, write_text
from pneumo_env.provenance import git_revision

DEFAULT_POLICIES = ("pid", "fuzzy_i", "p_feedforward", "gain_scheduled", "resistance_feedforward")
SCENARIOS = ("driving", "randomized", "steps", "robustness")


def build_parser() -> argparse.ArgumentParser:
    p = ArgumentParser(prog="pneumo-env thesis", description=__doc__.split("\n")[0])
    p.add_argument(
        "--policies",
        nargs="+",
        default=list(DEFAULT_POLICIES),
        help=f"controller names (baselines.CONTROLLERS), agent:NAME for a shipped trained "
        f"agent (agents/shipped/NAME) or agent:PATH for a run folder; default {DEFAULT_POLICIES}",
    )
    p.add_argument(
        "--config",
        action="append",
        default=[],
        metavar="NAME=YAML",
        help="config file for a controller (default: its tuned baselines/configs/<name>.yaml)",
    )
    p.add_argument(
        "--scenarios",
        nargs="+",
        default=["driving", "steps"],
        choices=SCENARIOS,
        help="driving: nominal cycle; randomized: randomised plant per seed; "
        "steps: step tests; robustness: coil temperature/diode/spread sweep",
    )
    p.add_argument(
        "--duration", type=duration_s, default=1800.0, help="driving-case length [s], 0.02-86400"
    )
    p.add_argument(
        "--seeds",
        type=non_negative_int,
        nargs="+",
        default=[0, 1, 2],
        help="reset seeds of the randomised runs (the nominal run uses the first)",
    )
    p.add_argument(
        "--robustness-duration",
        type=duration_s,
        default=300.0,
        help="cycle length of each robustness run [s]",
    )
    p.add_argument("--out", type=Path, default=Path("results/evaluation"), help="output folder")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG figures")
    p.add_argument("--no-progress", action="store_true", help="no tqdm bars")
    return p  # fmt: skip


def _policies(names: list[str], overrides: list[str]) -> list[Any]:
    """Controllers by name; ``agent:NAME`` loads a shipped trained agent, ``agent:PATH`` one
    from a run folder. An agent that cannot be loaded ends the command with one line."""
    # The application layer resolves names: the library (pneumo_env) never imports these.
    from agents.policy import load_agent
    from baselines import make_policy

    paths = {}
    for item in overrides:
        name, sep, path = item.partition("=")
        if not sep:
            raise UserError(f"--config {item!r}: expected NAME=YAML")
        paths[name] = path
    out = []
    for n in names:
        if n.startswith("agent:"):
            with user_input(f"--policies {n}", corrupt_file_errors()):
                out.append(load_agent(n.removeprefix("agent:")))
        else:
            with user_input(f"--policies {n}"):
                out.append(make_policy(n, paths.get(n)))
    return out


@cli_main("pneumo-env thesis")
def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    policies = _policies(args.policies, args.config)  # bad names fail before any folder is made
    out: Path = ensure_writable_dir(args.out, "--out folder")
    progress = not args.no_progress
    sections: list[str] = []
    keys = tuple(k for k, _ in tables.CYCLE_COLUMNS)
    started = time.time()
    revision = git_revision()  # at the start: a long run can outlive a commit

    def cycle_section(title: str, stem: str, rows: list[dict[str, Any]], trs: dict) -> None:
        agg = tables.aggregate(rows, keys)
        tables.write_csv(rows, out / f"{stem}.csv")
        sections.append(f"## {title}\n\n" + tables.markdown_table(agg, tables.CYCLE_COLUMNS))
        if not args.no_plots:
            plots.plot_cycle({k: v[0] for k, v in trs.items()}, out / f"{stem}_cycle.png", title)
            plots.plot_openings(agg, out / f"{stem}_openings.png")

    if "driving" in args.scenarios:
        rows, trs = scenarios.driving_case(
            policies, seeds=(args.seeds[0],), duration_s=args.duration, progress=progress
        )
        cycle_section(f"Driving case, nominal plant, {args.duration:g} s, seed {args.seeds[0]}",
                      "driving_nominal", rows, trs)  # fmt: skip
        sections.append(
            "Thesis (Tables 6.1-6.3, its measured cycle):\n\n"
            + tables.markdown_table(list(tables.THESIS_ROWS), tables.CYCLE_COLUMNS)
        )
    if "randomized" in args.scenarios:
        rows, trs = scenarios.driving_case(
            policies,
            seeds=tuple(args.seeds),
            randomized=True,
            duration_s=args.duration,
            progress=progress,
        )
        cycle_section(f"Driving case, randomised plant, {args.duration:g} s, seeds {args.seeds}"
                      " (mean ± std)", "driving_randomized", rows, trs)  # fmt: skip
    if "steps" in args.scenarios:
        rows, trs = scenarios.step_tests(policies)
        tables.write_csv(rows, out / "steps.csv")
        agg = tables.aggregate(rows, tuple(k for k, _ in tables.STEP_COLUMNS))
        sections.append(
            "## Step tests (mean over steps; settling band 2 % stroke)\n\n"
            + tables.markdown_table(agg, tables.STEP_COLUMNS)
        )
        if not args.no_plots:
            plots.plot_steps(trs, out / "steps.png")
    if "robustness" in args.scenarios:
        rows = scenarios.robustness(policies, duration_s=args.robustness_duration)
        tables.write_csv(rows, out / "robustness.csv")
        cols = (
            ("variant", "variant"),
            ("policy", "policy"),
            ("mean_rel_error_pct", "mean rel. error [%]"),
            ("openings_total", "openings"),
        )
        sections.append(f"## Robustness ({args.robustness_duration:g} s of the cycle)\n\n"
                        + tables.markdown_table(rows, cols, first="factor"))  # fmt: skip
        if not args.no_plots:
            plots.plot_robustness(rows, out / "robustness.png")

    command = "pneumo-env thesis " + " ".join(argv if argv is not None else sys.argv[1:])
    text = "# Evaluation\n\n`" + command + "`\n\n" + "\n".join(sections)
    write_text(out / "table.md", text)
    record = {"argv": list(argv if argv is not None else sys.argv[1:]), "command": command,
              "seeds": args.seeds, "git_revision": revision,
              "policies": [p.describe() for p in policies],
              "wall_time_s": time.time() - started}  # fmt: skip
    write_text(out / "run.json", json.dumps(record, indent=2, default=str))
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
