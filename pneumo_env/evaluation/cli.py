"""``pneumo-env evaluate``: the benchmark suite — policies × references × plant sets × seeds.

Examples::

    pneumo-env evaluate                                  # every controller, the whole suite
    pneumo-env evaluate --policies pid fuzzy_i agent:ppo_residual_fuzzy \\
        --reference driving_smooth chirp --plants nominal harsh --workers 2
    pneumo-env evaluate --policies pid --reference my_cycle.csv --plants my_plant.yaml \\
        --seeds 0 1 2 --hold-last

``--reference``: family names (``pneumo_env.benchmark``) or CSV files (``time_s,reference``);
``--plants``: plant-set names (``pneumo_env.plant_sets``) or randomisation YAML files;
``--seeds``: default each family's benchmark TEST seeds (1000-1009); a TRAIN seed warns.
The policies are scored per seed through the batched vector env
(:mod:`pneumo_env.evaluation.suite`), the rows aggregated into the scoreboard
(:mod:`pneumo_env.evaluation.scoreboard`): ``scoreboard.md``, ``report.html``, CSVs, Pareto
PNGs and ``run.json`` (the command, seeds, every policy's resolved config, the plant version,
package version and git revision) under ``--out``. The same from Python:
:func:`pneumo_env.evaluation.suite.run_jobs` and
:func:`pneumo_env.evaluation.scoreboard.write_report`.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import warnings
from pathlib import Path
from typing import Any

from pneumo_env.cliutil import ArgumentParser, cli_main, int_at_least, non_negative_int, user_input
from pneumo_env.errors import UserError
from pneumo_env.files import ensure_writable_dir, write_text
from pneumo_env.provenance import git_revision, package_version

CLASSIC = ("pid", "fuzzy_i", "p_feedforward", "gain_scheduled", "resistance_feedforward")
"""The default policies: the thesis's controllers and the beyond-the-thesis ones (the oracle is
too slow for the whole suite; name it explicitly)."""


def build_parser() -> argparse.ArgumentParser:
    from pneumo_env.benchmark import family_names
    from pneumo_env.plant_sets import PLANT_SETS

    p = ArgumentParser(prog="pneumo-env evaluate", description=__doc__.split("\n")[0])
    p.add_argument("--policies", nargs="+", default=list(CLASSIC),
                   help="controller names, CONTROLLER:CONFIG.yaml, agent:NAME (shipped), "
                   "agent:PATH (run folder) or table:FILE; "
                   f"default {list(CLASSIC)}")  # fmt: skip
    p.add_argument(
        "--reference",
        nargs="+",
        default=family_names(),
        metavar="FAMILY|FILE",
        help=f"reference families {family_names()} or CSV files; default all",
    )
    p.add_argument("--plants", nargs="+", default=list(PLANT_SETS), metavar="NAME|FILE",
                   help=f"plant sets {list(PLANT_SETS)} or YAML files; default all")  # fmt: skip
    p.add_argument("--seeds", nargs="+", type=non_negative_int, default=None,
                   help="episode seeds (default: each family's TEST seeds 1000-1009; a file's: "
                   "0-9)")  # fmt: skip
    p.add_argument(
        "--steps",
        type=int_at_least(1),
        default=None,
        help="PWM periods per episode (default: the family's duration, a file's length)",
    )
    p.add_argument(
        "--hold-last",
        action="store_true",
        help="a reference file shorter than --steps holds its last value",
    )
    p.add_argument("--plant-version", default="v1", help="base plant (v0 or v1)")
    p.add_argument(
        "--seeds-per-job",
        type=int_at_least(1),
        default=10,
        help="seeds run together in one batched vector env",
    )
    p.add_argument("--workers", type=int_at_least(1), default=1, help="worker processes")
    p.add_argument("--ray", action="store_true", help="run the jobs as tasks on a local Ray")
    p.add_argument("--ray-address", default=None, help="Ray cluster address (implies --ray)")
    p.add_argument(
        "--candidates",
        nargs="*",
        default=None,
        help="policies compared pairwise against --baselines (default: the agents and tables)",
    )
    p.add_argument(
        "--baselines",
        nargs="*",
        default=None,
        help="policies the candidates are compared with (default: the controllers)",
    )
    p.add_argument("--out", type=Path, default=Path("results/suite"), help="output folder")
    p.add_argument("--no-progress", action="store_true", help="no progress lines")
    return p  # fmt: skip


def reference_spec(item: str) -> str:
    """A family name as it is, anything else (a CSV path) as ``file:PATH``.

    Raises:
        UserError: neither a family nor an existing file.
    """
    from pneumo_env.benchmark import family_names

    if item in family_names():
        return item
    path = Path(item.removeprefix("file:"))
    if not path.is_file():
        raise UserError(
            f"--reference {item}: neither a reference family {family_names()} nor a CSV file"
        )
    return f"file:{path}"


def plant_spec(item: str) -> str:
    """A plant-set name or an existing YAML file (checked now, before any work).

    Raises:
        UserError: unknown name, missing or invalid file.
    """
    from pneumo_env.randomization import make_randomization

    with user_input(f"--plants {item}"):
        make_randomization(item)
    return item


def _describe(policies: list[str]) -> dict[str, Any]:
    """Every policy's resolved config (raises a UserError for a name that does not resolve)."""
    from pneumo_env.policies import make_policy

    out = {}
    for name in policies:
        with user_input(f"--policies {name}", (FileNotFoundError, ImportError, OSError)):
            policy = make_policy(name)
        out[name] = policy.describe() if hasattr(policy, "describe") else {"policy": name}
    return out


@cli_main("pneumo-env evaluate")
def main(argv: list[str] | None = None) -> int:
    from pneumo_env.benchmark import split_of
    from pneumo_env.evaluation.scoreboard import default_comparison, write_report
    from pneumo_env.evaluation.suite import Job, run_jobs, suite_jobs
    from pneumo_env.params import PLANT_VERSIONS

    args = build_parser().parse_args(argv)
    if args.plant_version not in PLANT_VERSIONS:
        raise UserError(f"--plant-version {args.plant_version!r}: one of {list(PLANT_VERSIONS)}")
    refs = [reference_spec(r) for r in args.reference]
    plants = [plant_spec(p) for p in args.plants]
    described = _describe(args.policies)  # bad names fail before any folder is made
    out: Path = ensure_writable_dir(args.out, "--out folder")
    jobs: list[Job] = []
    for ref in refs:
        if ref.startswith("file:"):
            seeds = list(args.seeds) if args.seeds is not None else list(range(10))
        else:
            seeds = list(args.seeds) if args.seeds is not None else None
            for s in seeds or []:
                if split_of(ref, s) == "train":
                    warnings.warn(
                        f"seed {s} is a TRAIN seed of {ref}: scores on it are not held out",
                        stacklevel=1,
                    )
        jobs += suite_jobs(args.policies, [ref], plants, seeds, seeds_per_job=args.seeds_per_job,
                           steps=args.steps, plant_version=args.plant_version,
                           hold_last=args.hold_last)  # fmt: skip
    started = time.time()
    revision = git_revision()  # the tree that ran the episodes, not the one at the end

    def progress(done: int, total: int, job: Job) -> None:
        if not args.no_progress:
            print(f"[{done}/{total}] {job.label} ({time.time() - started:.0f} s)", flush=True)

    with user_input("evaluate"):
        if args.ray or args.ray_address is not None:
            from pneumo_env.evaluation.ray_backend import run_jobs_ray

            rows = run_jobs_ray(jobs, address=args.ray_address, progress=progress)
        else:
            rows = run_jobs(jobs, workers=args.workers, progress=progress)
    learned, _ = default_comparison(args.policies)
    candidates = args.candidates if args.candidates is not None else learned
    baselines = args.baselines if args.baselines is not None else [
        p for p in args.policies if p not in candidates
    ]  # fmt: skip
    command = "pneumo-env evaluate " + " ".join(argv if argv is not None else sys.argv[1:])
    meta = (f"`{command}` — {len(rows)} episodes, {sum(r['steps'] for r in rows):,} PWM "
            f"periods, plant {args.plant_version}, {time.time() - started:.0f} s wall")  # fmt: skip
    paths = write_report(rows, out, candidates=candidates, baselines=baselines, meta=meta)
    record = {
        "command": command,
        "argv": list(argv if argv is not None else sys.argv[1:]),
        "references": refs,
        "plant_sets": plants,
        "seeds": sorted({r["seed"] for r in rows}),
        "plant_version": args.plant_version,
        "package_version": package_version(),
        "git_revision": revision,
        "policies": described,
        "wall_time_s": round(time.time() - started, 1),
        "cpu_s": round(sum(r["cpu_s_per_seed"] for r in rows), 1),
    }
    write_text(out / "run.json", json.dumps(record, indent=2, default=str))
    print(f"scoreboard: {paths['markdown']}  report: {paths['html']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
