"""Command line: ``pneumo-env demo`` (the README's main job), ``calibrate``, ``make-logs``."""

from __future__ import annotations

import argparse
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="pneumo-env", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    demo = sub.add_parser(
        "demo",
        help="simulate the thesis's Figure 5.6 experiment and the "
        "chapter-5 properties; write a PNG and a summary",
    )
    demo.add_argument("--out", type=Path, default=Path("results/demo"), help="output folder")
    from pneumo_env.calibration import cli as calibration_cli

    cal = sub.add_parser("calibrate", help="fit plant parameters to a bench log (thesis ch. 3-4)")
    calibration_cli.add_calibrate_arguments(cal)
    logs = sub.add_parser("make-logs", help="generate synthetic bench logs from a perturbed plant")
    calibration_cli.add_make_logs_arguments(logs)
    args = parser.parse_args(argv)
    if args.command == "demo":
        from pneumo_env.demo import run

        run(args.out)
        return 0
    if args.command == "calibrate":
        return calibration_cli.run_calibrate(args)
    return calibration_cli.run_make_logs(args)


if __name__ == "__main__":
    raise SystemExit(main())
