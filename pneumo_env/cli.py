"""Command line: ``pneumo-env demo`` (the README's main job), ``evaluate`` (the benchmark
suite), ``thesis`` (the thesis's tables on its cycle), ``calibrate``, ``make-logs``."""

from __future__ import annotations

import sys
from pathlib import Path

from pneumo_env.cliutil import ArgumentParser, cli_main
from pneumo_env.files import ensure_writable_dir


@cli_main("pneumo-env")
def main(argv: list[str] | None = None) -> int:
    """Entry point of ``pneumo-env``: a user error is one stderr line and exit code 2."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["evaluate"]:  # its own parser: pneumo-env evaluate --help
        from pneumo_env.evaluation.cli import main as evaluate_main

        return evaluate_main(argv[1:])
    if argv[:1] == ["thesis"]:
        from pneumo_env.evaluation.thesis_cli import main as thesis_main

        return thesis_main(argv[1:])
    parser = ArgumentParser(prog="pneumo-env", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser(
        "evaluate",
        help="the benchmark suite: policies x reference families x plant sets x seeds, "
        "scoreboard, Pareto charts, HTML report (see pneumo-env evaluate --help)",
    )
    sub.add_parser(
        "thesis",
        help="the thesis's Tables 6.1-6.3 and Figures 6.12-6.15 on the shipped 1800 s cycle, "
        "step tests and plant variants (see pneumo-env thesis --help)",
    )
    demo = sub.add_parser(
        "demo",
        help="simulate the thesis's Figure 5.6 experiment and the "
        "chapter-5 properties; write a PNG and a summary",
    )
    demo.add_argument("--out", type=Path, default=Path("results/demo"), help="output folder")
    demo.add_argument(
        "--quick",
        action="store_true",
        help="plant properties and a 120 s comparison only (for smoke tests)",
    )
    from pneumo_env.calibration import cli as calibration_cli

    cal = sub.add_parser("calibrate", help="fit plant parameters to a bench log (thesis ch. 3-4)")
    calibration_cli.add_calibrate_arguments(cal)
    logs = sub.add_parser("make-logs", help="generate synthetic bench logs from a perturbed plant")
    calibration_cli.add_make_logs_arguments(logs)
    args = parser.parse_args(argv)
    if args.command == "demo":
        from pneumo_env.demo import run

        run(ensure_writable_dir(args.out, "--out folder"), quick=args.quick)
        return 0
    if args.command == "calibrate":
        return calibration_cli.run_calibrate(args)
    return calibration_cli.run_make_logs(args)


if __name__ == "__main__":
    raise SystemExit(main())
