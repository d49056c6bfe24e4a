"""Command line: ``pneumo-env demo`` (the README's main job) and ``pneumo-env bench``."""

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
    args = parser.parse_args(argv)
    if args.command == "demo":
        from pneumo_env.demo import run

        run(args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
