"""Build the shipped agents, ``agents/shipped/<name>/``, from run folders; or verify them.

Usage::

    python scripts/ship_agents.py                    # the demo's agents (SOURCES)
    python scripts/ship_agents.py runs/a runs/b      # exactly these (others are removed)
    python scripts/ship_agents.py runs/a::name_a     # shipped under another name
    python scripts/ship_agents.py --verify           # replay every golden record

Each shipped agent gets its model (and ``vecnormalize.pkl``), its frozen resolved config
(a residual agent's base controller with every field of its config), a golden evaluation
record that it must reproduce exactly, its TEST-split suite scores from the committed
scoreboard (``suite_scores.json``, overall, per family and per plant set; ``--scores``) and a
manifest (version, source, SHA-256 of each file). Commit the result;
``tests/packaging/test_shipped_agents.py`` checks it.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEST = ROOT / "agents" / "shipped"
"""The shipped set of the checkout (package data of ``agents``)."""
SCOREBOARD = ROOT / "docs" / "scoreboard"
"""The committed TEST-split scoreboard (``pneumo-env evaluate``), source of suite_scores.json."""
SOURCES = {
    "v1_residual_pid": "runs/v1_residual_pid__opening_weight=2_s100",
    "v1_residual_fuzzy": "runs/v1_residual_fuzzy_w2_long",
    "v1_ppo_scratch": "runs/v1_ppo_scratch",
    "v1_sac_scratch": "runs/v1_sac_scratch",
    "v1_dagger_ppo": "runs/v1_dagger_h8_ppo__opening_weight=0.5_s100",
    "v1_dagger_ppo_w1": "runs/v1_dagger_h8_ppo__opening_weight=1_s100",
    "v1_dagger_ppo_mix": "runs/v1_dagger_h8_ppo_kl_mix__opening_weight=0.5_s200",
    "v1_dagger_l1_ppo": "runs/v1_dagger_h8_l1_ppo_kl_mix__opening_weight=0.25_s200",
    "v1_dagger_feat_ppo": "runs/v1_dagger_h8_l1_feat_ppo_kl_mix__opening_weight=0.25_s100",
    "v1_dagger_feat300_ppo": "runs/v1_dagger_h8_l1_feat300_ppo_kl_mix__opening_weight=0.25_s200",
    "v1_dagger_fine_ppo": (
        "runs/v1_dagger_h8_l1_feat300_fine_ppo_kl_mix_std__opening_weight=0.25_s100"
    ),
    "v1_dagger_h16_ppo": (
        "runs/v1_dagger_h16_l1_feat300_fine_big_ppo_kl_mix_std__opening_weight=0.25_s100"
    ),
    "v1_dagger_anchor_ppo": (
        "runs/v1_dagger_h16_l1_feat300_ramp_big_ppo_kl_mix_std_anchor_fw8__opening_weight=0.25_s100"
    ),
    "v1_dagger_polish_ppo": (
        "runs/v1_dagger_anchor_ppo_polish__learning_rate=2e-05_anchor_weight=16"
        "_g1_opening_weight=4_g0_anchor_weight=64_s100"
    ),
}
"""The run folder each demo agent ships from (the opening-weight sweep's trials keep their
names in runs/; chosen on validation seeds, docs/agents.md)."""


def main(argv: list[str] | None = None) -> int:
    from agents import catalog, shipping
    from pneumo_env.demo import DEMO_AGENTS

    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument(
        "runs",
        nargs="*",
        type=str,
        help=f"run folders to ship, RUN or RUN::NAME (default: {SOURCES})",
    )
    p.add_argument("--dest", type=Path, default=DEST, help="the shipped set's folder")
    p.add_argument("--verify", action="store_true", help="only replay the golden records")
    p.add_argument(
        "--scores", type=Path, default=SCOREBOARD,
        help="suite folder whose TEST rows give each agent's suite_scores.json (the agent as "
        "agent:NAME or agent:SOURCE; default %(default)s)",
    )  # fmt: skip
    args = p.parse_args(argv)
    if args.verify:
        for name in catalog.shipped_names():
            shipping.verify(name)
            print(f"{name}: golden record reproduced")
        return 0
    specs = args.runs or [f"{ROOT / SOURCES.get(n, 'runs/' + n)}::{n}" for n in DEMO_AGENTS]
    runs = [Path(s.rpartition("::")[0] or s) for s in specs]
    names = [s.rpartition("::")[2] if "::" in s else None for s in specs]
    command = " ".join(["python scripts/ship_agents.py", *(argv or sys.argv[1:])])
    scores = {}
    if (args.scores / "rows.csv").is_file():
        with open(args.scores / "rows.csv", newline="") as fh:
            rows = list(csv.DictReader(fh))
        run = json.loads((args.scores / "run.json").read_text())
        for run_dir, given in zip(runs, names, strict=True):
            name = given or run_dir.name
            full = run_dir.resolve()
            rel = full.relative_to(ROOT) if full.is_relative_to(ROOT) else run_dir
            for alias in (f"agent:{name}", f"agent:{rel}"):
                found = shipping.suite_scores(rows, alias, run)
                if found is not None:
                    scores[name] = found
                    break
    for d in shipping.ship_set(runs, args.dest, command, ROOT, names, scores):
        manifest = json.loads((d / catalog.MANIFEST).read_text())
        note = "with TEST scores" if d.name in scores else "no TEST scores found"
        print(f"shipped {d.name} v{manifest['version']} from {manifest['source']} ({note})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
