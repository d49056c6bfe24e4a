"""Trained agents and the thesis controllers side by side on the 1800 s driving case.

Usage::

    python -m agents.evaluate                       # shipped agents, 5 seeds, both plants
    python -m agents.evaluate --seeds 0 1 --duration 300 --out results/agents_quick
    python -m agents.evaluate --curves-only --agents runs/a runs/b --out docs/figures

An agent is a shipped agent's name (``ppo_randomized``) or a path to a run folder
(``runs/a``, ``./a``); see :mod:`agents.catalog`.

Scores every policy with the evaluation harness of :mod:`pneumo_env.evaluation` (the same
code scores the classic controllers and the agents) on the nominal and on the randomised
driving case, over the given seeds, and writes ``comparison.md`` / ``comparison.csv``
(mean ± std over seeds), the per-seed rows, and ``learning_curves.png`` with the
baselines' levels on the same held-out episodes drawn in (one panel per evaluation env).
"""

from __future__ import annotations

import csv
import io
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from pneumo_env.cliutil import (
    ArgumentParser,
    cli_main,
    corrupt_file_errors,
    duration_s,
    non_negative_int,
    user_input,
)
from pneumo_env.errors import UserError
from pneumo_env.files import atomic_write, ensure_writable_dir, read_text, savefig, write_text
from pneumo_env.loading import read_mapping

DEFAULT_BASELINES = ("pid", "fuzzy_i", "p_feedforward")


def load_policies(agents: list[str], baseline_names: list[str]) -> list[Any]:
    """The baselines and the agents (shipped names or run folders; one that cannot be
    loaded raises, naming it)."""
    from agents.policy import SB3Policy
    from baselines import make_policy

    policies: list[Any] = []
    for n in baseline_names:
        with user_input(f"--baselines {n}"):
            policies.append(make_policy(n, None))
    for a in agents:
        with user_input(f"--agents {a}", corrupt_file_errors()):
            policies.append(SB3Policy(a))
    return policies


def scenario_key(cfg: dict[str, Any]) -> str:
    """The held-out evaluation a run's curve is on (its env ID and non-observation options)."""
    from agents.policy import POLICY_ENV_KWARGS

    kw = {k: v for k, v in (cfg.get("eval_env_kwargs") or {}).items()}
    for k in POLICY_ENV_KWARGS:
        kw.pop(k, None)
    return yaml.safe_dump({"id": cfg["eval_env_id"], "seeds": cfg["eval_seeds"], **kw})


RUN_CONFIG_KEYS = ("name", "algo", "eval_env_id", "eval_seeds")
"""Keys of a run's resolved ``config.yaml`` that the comparison reads."""


def _folder(run_dir: Any) -> Path:
    """A run folder, or a shipped agent's folder by name."""
    from agents import catalog

    return Path(str(catalog.folder(run_dir))) if isinstance(run_dir, str) else Path(run_dir)


def read_run_config(run_dir: Any) -> dict[str, Any]:
    """A run folder's resolved ``config.yaml``.

    Raises:
        UserError: the file is missing, corrupt or lacks one of :data:`RUN_CONFIG_KEYS`.
    """
    path = _folder(run_dir) / "config.yaml"
    cfg = read_mapping(path, "resolved TrainConfig")
    missing = [k for k in RUN_CONFIG_KEYS if k not in cfg]
    if missing:
        raise UserError(f"{path}: not a run config of agents.train: no {missing}")
    return cfg


def read_curve(run_dir: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A run's ``learning_curve.csv``: environment steps, held-out return mean and std.

    ``run_dir``: a run folder, or a shipped agent's name or folder.

    Raises:
        UserError: the file is missing, unreadable, empty or lacks a column.
    """
    path = _folder(run_dir) / "learning_curve.csv"
    with user_input(str(path)):
        rows = list(csv.DictReader(io.StringIO(read_text(path, "learning-curve CSV"))))
        steps = np.array([float(r["timesteps"]) for r in rows])
        mean = np.array([float(r["return_mean"]) for r in rows])
        std = np.array([float(r["return_std"]) for r in rows])
    if steps.size == 0:
        raise UserError(f"{path}: no evaluation rows")
    return steps, mean, std


def baseline_level(name: str, cfg: dict[str, Any]) -> float:
    """A baseline's mean return on the held-out episodes of a run's ``config.yaml``."""
    from agents.train import TrainConfig, evaluate
    from baselines import make_policy

    policy = make_policy(name, None)
    kwargs = {**(cfg.get("eval_env_kwargs") or {}), **getattr(policy, "env_kwargs", {})}
    tc = TrainConfig(
        eval_env_id=cfg["eval_env_id"], eval_seeds=list(cfg["eval_seeds"]), eval_env_kwargs=kwargs
    )
    return float(evaluate(policy, tc)["return_mean"])


def learning_curves(agent_dirs: list[str], baseline_names: list[str], path: Path) -> None:
    """Learning curves of the agents, one panel per held-out evaluation env, with each
    baseline's return on the same held-out episodes drawn in."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    groups: dict[str, list[tuple[int, Any, dict[str, Any]]]] = {}
    for i, spec in enumerate(agent_dirs):
        if str(spec).endswith(".zip"):
            continue
        d = _folder(spec)
        if not (d / "learning_curve.csv").is_file():
            continue
        cfg = read_run_config(d)
        groups.setdefault(scenario_key(cfg), []).append((i, d, cfg))
    if not groups:
        return
    fig, axes = plt.subplots(len(groups), 1, figsize=(8, 4.2 * len(groups)), squeeze=False)
    for ax, runs in zip(axes[:, 0], groups.values(), strict=True):
        shown: list[float] = []  # what sets the y range: baselines and curves after step 0
        for i, d, cfg in runs:
            x, y, s = read_curve(d)
            label = f"{cfg['algo'].upper()} ({cfg['name']})"
            if cfg.get("residual"):
                label += f" on {cfg['residual']['base']}"
            ax.errorbar(x, y, yerr=s, marker="o", ms=3, capsize=2, color=f"C{i}", label=label)
            shown += y[1:].tolist()
        cfg = runs[0][2]
        for j, name in enumerate(baseline_names):
            level = baseline_level(name, cfg)
            ax.axhline(level, ls="--", color=f"C{len(agent_dirs) + j}", label=f"{name}")
            shown.append(level)
        lo, hi = min(shown), max(shown)
        pad = 0.15 * (hi - lo) + 1e-9
        ax.set_ylim(lo - pad, hi + pad)  # an untrained first evaluation may fall below
        task = yaml.safe_load(scenario_key(cfg))
        extra = ", ".join(f"{k}={v}" for k, v in task.items() if k not in ("id", "seeds"))
        ax.set_title(
            f"held-out {cfg['eval_env_id']}, seeds {cfg['eval_seeds'][0]}…"
            f"{cfg['eval_seeds'][-1]}, {extra or 'reference: random steps, default reward'}",
            fontsize=9,
        )
        ax.set_xlabel("environment steps")
        ax.set_ylabel("held-out episode return")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    savefig(fig, path, dpi=110)
    plt.close(fig)


COLUMNS = (
    ("mean_rel_error_pct", "mean rel. error (4.1) [%]"),
    ("max_rel_error_pct", "max rel. error (4.2) [%]"),
    ("openings_supply", "openings supply"),
    ("openings_exhaust", "openings exhaust"),
    ("openings_total", "openings Σ"),
)


def per_seed_table(rows: list[dict[str, Any]], key: str, label: str) -> str:
    """One metric, one row per policy and one column per seed (blank: not evaluated)."""
    from pneumo_env.evaluation.tables import _fmt

    seeds = sorted({int(r["seed"]) for r in rows})
    cells: dict[str, dict[int, float]] = {}
    for r in rows:
        cells.setdefault(r["policy"], {})[int(r["seed"])] = float(r[key])
    lines = [
        f"| {label} | " + " | ".join(f"seed {s}" for s in seeds) + " |",
        "|---" * (len(seeds) + 1) + "|",
    ]
    for policy, by_seed in cells.items():
        row = [_fmt(by_seed[s]) if s in by_seed else "" for s in seeds]
        lines.append(f"| {policy} | " + " | ".join(row) + " |")
    return "\n".join(lines) + "\n"


def tables(rows: list[dict[str, Any]]) -> tuple[str, list[dict[str, Any]]]:
    """Markdown (one table per plant, with the number of seeds behind each row, then the
    randomised plant's error and openings seed by seed) and the aggregated rows (mean ±
    population std over seeds)."""
    from pneumo_env.evaluation.tables import aggregate, markdown_table

    keys = tuple(k for k, _ in COLUMNS)
    text, table_rows = "", []
    for plant in ("nominal", "randomised"):
        table = aggregate([r for r in rows if r["plant"] == plant], keys)
        for row in table:
            row["plant"] = plant
        table_rows += table
        text += f"\n## {plant} plant\n\n" + markdown_table(table, (("runs", "seeds"), *COLUMNS))
    randomised = [r for r in rows if r["plant"] == "randomised"]
    if randomised:
        text += "\n## randomised plant, seed by seed\n\n"
        text += per_seed_table(randomised, "mean_rel_error_pct", "mean rel. error (4.1) [%]")
        text += "\n" + per_seed_table(randomised, "openings_total", "openings Σ")
    return text, table_rows


def merge(dirs: list[Path], out: Path) -> str:
    """One table from the ``per_seed.csv`` of several evaluation folders.

    A row (policy, plant, seed) found in more than one folder (the baselines) must agree
    to 1e-9 in every metric; it is kept once. Two different policies must not share a name.
    """
    from pneumo_env.evaluation.tables import write_csv

    seen: dict[tuple[str, str, str], dict[str, Any]] = {}
    for d in dirs:
        for row in csv.DictReader((d / "per_seed.csv").open()):
            key = (row["policy"], row["plant"], row["seed"])
            metrics = {k: float(row[k]) for k, _ in COLUMNS}
            if key in seen:
                old = {k: float(seen[key][k]) for k, _ in COLUMNS}
                if any(abs(old[k] - metrics[k]) > 1e-9 for k in metrics):
                    raise ValueError(f"{d}: {key} differs from an earlier folder's row")
                continue
            seen[key] = {**row, **metrics}
    rows = list(seen.values())
    seeds = sorted({int(r["seed"]) for r in rows})
    text, table_rows = tables(rows)
    header = (
        f"# Agents vs thesis controllers, driving case, seeds {seeds} (mean ± std over seeds)"
        "\n\nMerged by `python -m agents.evaluate --merge "
        f"{' '.join(map(str, dirs))} --out {out}` from the folders' own commands:\n\n"
    )
    for d in dirs:
        first = (d / "comparison.md").read_text().split("Command: ", 1)[-1].splitlines()[0]
        header += f"- `{d}`: {first}\n"
    out.mkdir(parents=True, exist_ok=True)
    write_csv(rows, out / "per_seed.csv")
    write_csv(table_rows, out / "comparison.csv")
    write_text(out / "comparison.md", header + text)
    return header + text


@cli_main("python -m agents.evaluate")
def main(argv: list[str] | None = None) -> int:
    """Entry point: a user error is one stderr line and exit code 2."""
    from pneumo_env.evaluation.scenarios import driving_case
    from pneumo_env.evaluation.tables import write_csv

    ap = ArgumentParser(prog="python -m agents.evaluate", description=__doc__.splitlines()[0])
    ap.add_argument(
        "--agents",
        nargs="*",
        default=None,
        help="shipped agents' names or run folders (their model.zip) or .zip models inside "
        "run folders (default: every shipped agent)",
    )
    ap.add_argument("--baselines", nargs="*", default=list(DEFAULT_BASELINES))
    ap.add_argument("--seeds", nargs="*", type=non_negative_int, default=[0, 1, 2, 3, 4])
    ap.add_argument(
        "--duration", type=duration_s, default=1800.0, help="seconds of the cycle, 0.02-86400"
    )
    ap.add_argument("--out", type=Path, default=Path("results/agents"))
    ap.add_argument(
        "--merge",
        nargs="+",
        type=Path,
        metavar="DIR",
        help="only merge the per_seed.csv of earlier evaluation folders into one table",
    )
    ap.add_argument(
        "--curves-only",
        action="store_true",
        help="only draw learning_curves.png of the --agents (with the baselines' levels) in --out",
    )
    args = ap.parse_args(argv)
    if args.agents is None:
        from agents.catalog import shipped_names

        args.agents = shipped_names()
    from baselines import make_config

    for name in args.baselines:  # an unknown name fails here, not after the long work
        with user_input(f"--baselines {name}"):
            make_config(name)
    ensure_writable_dir(args.out, "--out folder")
    if args.curves_only:
        learning_curves(args.agents, args.baselines, args.out / "learning_curves.png")
        print(f"wrote {args.out / 'learning_curves.png'}")
        return 0
    if args.merge:
        print(merge(args.merge, args.out))
        return 0
    policies = load_policies(args.agents, args.baselines)
    rows: list[dict[str, Any]] = []
    text = (
        f"# Agents vs thesis controllers, driving case {args.duration:g} s, "
        f"seeds {args.seeds} (mean ± std over seeds)\n\n"
        f"Command: `python -m agents.evaluate --agents {' '.join(args.agents)} "
        f"--baselines {' '.join(args.baselines)} --seeds {' '.join(map(str, args.seeds))} "
        f"--duration {args.duration:g}`\n"
    )
    for randomized in (False, True):
        r, _ = driving_case(
            policies,
            seeds=tuple(args.seeds),
            randomized=randomized,
            duration_s=args.duration,
            progress=True,
        )
        rows += r
    body, table_rows = tables(rows)
    text += body
    write_csv(rows, args.out / "per_seed.csv")
    write_csv(table_rows, args.out / "comparison.csv")
    write_text(args.out / "comparison.md", text)
    print(text)
    learning_curves(args.agents, args.baselines, args.out / "learning_curves.png")
    with atomic_write(args.out / "seeds.npy", "wb") as fh:
        np.save(fh, np.array(args.seeds))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
