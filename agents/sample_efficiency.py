"""Residual vs from-scratch sample efficiency, from the runs' learning curves.

Usage::

    python -m agents.sample_efficiency runs/ppo_residual_pff runs/ppo_randomized \\
        runs/ppo_residual_fuzzy runs/ppo_mixture_scratch

Prints a Markdown table: each run's held-out return (mean over its evaluation seeds) at
fixed numbers of environment steps, its best return, and the first step at which it reached
the return of every baseline named with ``--levels`` on the same held-out episodes. Only
runs evaluated on the same held-out episodes (same env, options and seeds) are comparable;
the table says which episodes each run was scored on.
"""

from __future__ import annotations

import numpy as np

from agents.evaluate import baseline_level, read_curve, read_run_config, scenario_key
from pneumo_env.cliutil import ArgumentParser, cli_main, user_input

CHECKPOINTS = (0, 100_000, 250_000, 500_000, 1_000_000, 2_000_000, 3_000_000)


def return_at(steps: np.ndarray, returns: np.ndarray, n: float) -> float | None:
    """The last held-out return evaluated at or before ``n`` steps (None if past the run)."""
    if n > steps[-1] or n < steps[0]:
        return None
    return float(returns[np.searchsorted(steps, n, side="right") - 1])


def first_reaching(steps: np.ndarray, returns: np.ndarray, level: float) -> float | None:
    hit = np.nonzero(returns >= level)[0]
    return float(steps[hit[0]]) if hit.size else None


@cli_main("python -m agents.sample_efficiency")
def main(argv: list[str] | None = None) -> int:
    """Entry point: a user error is one stderr line and exit code 2."""
    ap = ArgumentParser(
        prog="python -m agents.sample_efficiency", description=__doc__.splitlines()[0]
    )
    ap.add_argument("runs", nargs="+", help="run folders with learning_curve.csv")
    ap.add_argument("--levels", nargs="*", default=["pid", "fuzzy_i", "p_feedforward"])
    args = ap.parse_args(argv)
    from baselines import make_config

    for name in args.levels:  # an unknown name fails here, not after the first runs
        with user_input(f"--levels {name}"):
            make_config(name)
    head = ["run", "residual on", "held-out episodes"]
    head += [f"return @ {n / 1e6:g}M" for n in CHECKPOINTS] + ["best"]
    head += [f"steps to {name}" for name in args.levels]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    levels_cache: dict[str, tuple[str, dict[str, float]]] = {}
    runs = [(read_run_config(d), *read_curve(d)[:2]) for d in args.runs]  # inputs first
    for cfg, steps, returns in runs:
        kw = cfg.get("eval_env_kwargs") or {}
        episodes = f"{cfg['eval_env_id']} {kw.get('reference', 'random_steps')}"
        if kw.get("opening_weight") is not None:
            episodes += f", w_open {kw['opening_weight']}"
        key = scenario_key(cfg)  # the levels belong to the whole task, not only its label
        if key not in levels_cache:
            levels_cache[key] = (episodes, {n: baseline_level(n, cfg) for n in args.levels})
        cells = [cfg["name"], (cfg.get("residual") or {}).get("base", "—"), episodes]
        for n in CHECKPOINTS:
            v = return_at(steps, returns, n)
            cells.append("" if v is None else f"{v:.1f}")
        cells.append(f"{returns.max():.1f}")
        for name in args.levels:
            s = first_reaching(steps, returns, levels_cache[key][1][name])
            cells.append("never" if s is None else f"{s / 1e3:.0f}k")
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    for episodes, levels in levels_cache.values():
        parts = ", ".join(f"{n} {v:.1f}" for n, v in levels.items())
        lines.append(f"Baseline returns on {episodes}: {parts}.")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
