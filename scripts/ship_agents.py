"""Build the shipped agents, ``agents/shipped/<name>/``, from run folders; or verify them.

Usage::

    python scripts/ship_agents.py                    # the demo's agents from runs/
    python scripts/ship_agents.py runs/a runs/b      # exactly these (others are removed)
    python scripts/ship_agents.py --verify           # replay every golden record

Each shipped agent gets its model (and ``vecnormalize.pkl``), its frozen resolved config
(a residual agent's base controller with every field of its config), a golden evaluation
record that it must reproduce exactly, and a manifest (version, source, SHA-256 of each
file). Commit the result; ``tests/packaging/test_shipped_agents.py`` checks it.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEST = ROOT / "agents" / "shipped"
"""The shipped set of the checkout (package data of ``agents``)."""


def main(argv: list[str] | None = None) -> int:
    from agents import catalog, shipping
    from pneumo_env.demo import DEMO_AGENTS

    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument(
        "runs",
        nargs="*",
        type=Path,
        help=f"run folders to ship (default: runs/<name> for {list(DEMO_AGENTS)})",
    )
    p.add_argument("--dest", type=Path, default=DEST, help="the shipped set's folder")
    p.add_argument("--verify", action="store_true", help="only replay the golden records")
    args = p.parse_args(argv)
    if args.verify:
        for name in catalog.shipped_names():
            shipping.verify(name)
            print(f"{name}: golden record reproduced")
        return 0
    runs = args.runs or [ROOT / "runs" / n for n in DEMO_AGENTS]
    command = " ".join(["python scripts/ship_agents.py", *(argv or sys.argv[1:])])
    for d in shipping.ship_set(runs, args.dest, command, ROOT):
        manifest = json.loads((d / catalog.MANIFEST).read_text())
        print(f"shipped {d.name} v{manifest['version']} from {manifest['source']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
