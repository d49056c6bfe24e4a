"""Sweep training runs over hyperparameters and training seeds, locally or on Ray Tune.

Usage::

    python -m agents.sweep --config configs/agents/ppo_residual_fuzzy.yaml \\
        --grid opening_weight=0.01,0.02,0.05 --seeds 100 200 [--ray] [--ray-address ADDR]

Every combination of the ``--grid`` values and the ``--seeds`` is one trial: the config with
those overrides, trained by :func:`agents.train.train` (the same code path as
``python -m agents.train``), named ``<name>__<key>=<value>..._s<seed>`` and written under the
config's ``out_dir`` (``runs/``). A grid key is a top-level :class:`~agents.train.TrainConfig`
field or a dotted path into one (``env_kwargs.<option>``, ``algo_kwargs.<option>``,
``env_groups.<j>.env_kwargs.<option>`` for env group j); ``opening_weight`` sets
``env_kwargs.opening_weight`` and ``eval_env_kwargs.opening_weight`` (each value is one point of
the error-against-openings Pareto curve). Without ``--ray`` the trials run one after the other
in this process; with ``--ray`` each trial is a Ray Tune trial on a local instance, with
``--ray-address`` on a cluster.
A trial depends only on its config, so the runs are the same whichever backend ran them
(``tests/agents/test_sweep.py``). The sweep writes ``<out_dir>/<sweep name>.sweep.json``:
one row per trial with its overrides and its final held-out evaluation.
"""

from __future__ import annotations

import argparse
import itertools
import json
from pathlib import Path
from typing import Any

import yaml

SHORTHANDS = {"opening_weight": ("env_kwargs.opening_weight", "eval_env_kwargs.opening_weight")}
"""Grid keys that set several fields: the opening weight of the training and of the held-out
evaluation env (the learning curve and the best model then use the trial's own reward)."""


def parse_grid(items: list[str]) -> dict[str, list[Any]]:
    """``key=v1,v2`` items to {key: [v1, v2]} (values parsed as YAML)."""
    grid: dict[str, list[Any]] = {}
    for item in items:
        key, sep, values = item.partition("=")
        if not sep or not values:
            raise ValueError(f"--grid expects key=v1,v2,..., got {item!r}")
        grid[key] = [yaml.safe_load(v) for v in values.split(",")]
    return grid


def apply_override(data: dict[str, Any], key: str, value: Any) -> None:
    """Set ``key`` in a mapping: a :data:`SHORTHANDS` key or a dotted path of mapping keys
    and list indices (``field``, ``field.option``, ``env_groups.1.env_kwargs.opening_weight``:
    the second env group's option). The mappings and lists on the path are copied, never
    changed in place; a path through a missing list item or a non-container is an error
    naming the key."""
    if key in SHORTHANDS:
        for target in SHORTHANDS[key]:
            apply_override(data, target, value)
        return
    head, _, tail = key.partition(".")
    if not tail:
        data[head] = value
        return
    data[head] = _override_in(data.get(head), tail, value, key)


def _override_in(node: Any, path: str, value: Any, key: str) -> Any:
    """A copy of ``node`` (a mapping, a list or None) with ``path`` set to ``value``."""
    head, _, tail = path.partition(".")
    if isinstance(node, list):
        if not head.isdigit() or int(head) >= len(node):
            raise ValueError(
                f"--grid key {key!r}: {head!r} is not an index of a list of {len(node)}"
            )
        out: Any = list(node)
        i: Any = int(head)
        child = out[i]
    elif node is None or isinstance(node, dict):
        out, i = dict(node or {}), head
        child = out.get(i)
    else:
        raise ValueError(f"--grid key {key!r}: {head!r} is inside a {type(node).__name__}")
    out[i] = _override_in(child, tail, value, key) if tail else value
    return out


def _tag(key: str) -> str:
    """A grid key's name in a run name: its last part, after ``g<j>_`` for env group j's."""
    parts = key.split(".")
    group = f"g{parts[1]}_" if parts[0] == "env_groups" and len(parts) > 2 else ""
    return group + parts[-1]


def trial_configs(
    base: dict[str, Any], grid: dict[str, list[Any]], seeds: list[int]
) -> list[dict[str, Any]]:
    """One config mapping per grid point × seed, each with its own run name."""
    keys = list(grid)
    out = []
    for values in itertools.product(*(grid[k] for k in keys)):
        for seed in seeds:
            data = json.loads(json.dumps(base))  # a deep copy of plain data
            tag = "_".join(f"{_tag(k)}={v}" for k, v in zip(keys, values, strict=True))
            for k, v in zip(keys, values, strict=True):
                apply_override(data, k, v)
            data["seed"] = seed
            data["name"] = f"{base.get('name', 'run')}__{tag + '_' if tag else ''}s{seed}"
            out.append(data)
    return out


def run_trial(data: dict[str, Any]) -> dict[str, Any]:
    """Train one trial; its overrides and final held-out evaluation."""
    from agents.train import TrainConfig, train

    cfg = TrainConfig(**data)
    run_dir = train(cfg)
    final = json.loads((run_dir / "final_eval.json").read_text())
    return {"name": cfg.name, "run_dir": str(run_dir), "seed": cfg.seed, **final}


def _tune_trainable(config: dict[str, Any]) -> None:  # pragma: no cover - runs inside Ray
    from ray import tune

    tune.report(run_trial(config["trial"]))


def absolute_paths(trial: dict[str, Any]) -> dict[str, Any]:
    """The trial with its ``out_dir`` and ``init_from`` made absolute (from this process's
    working folder): Ray Tune runs a trial in a working folder of its own, where a relative
    ``runs`` or ``runs/x/model.zip`` would not be these."""
    out = {**trial, "out_dir": str(Path(trial.get("out_dir", "runs")).resolve())}
    if out.get("init_from"):
        out["init_from"] = str(Path(out["init_from"]).resolve())
    return out


def run_sweep(
    trials: list[dict[str, Any]], *, ray: bool = False, address: str | None = None
) -> list[dict[str, Any]]:
    """Run the trials locally (in order) or as Ray Tune trials; rows in trial order.

    Each trial's paths are made absolute first (:func:`absolute_paths`).
    """
    trials = [absolute_paths(t) for t in trials]
    if not ray:
        return [run_trial(t) for t in trials]
    from ray import tune

    from pneumo_env.evaluation.ray_backend import init_ray

    init_ray(address)
    tuner = tune.Tuner(
        tune.with_resources(_tune_trainable, {"cpu": 1}),
        param_space={"trial": tune.grid_search(trials)},
        tune_config=tune.TuneConfig(num_samples=1),
        run_config=tune.RunConfig(
            storage_path=str(Path(trials[0].get("out_dir", "runs")).resolve() / "_tune"),
            verbose=0,
        ),
    )
    results = tuner.fit()
    by_name = {}
    for r in results:
        if r.error is not None:
            raise RuntimeError(f"Ray Tune trial failed: {r.error}")
        by_name[r.metrics["name"]] = {k: r.metrics[k] for k in ("name", "run_dir", "seed")}
        by_name[r.metrics["name"]].update(
            {k: v for k, v in r.metrics.items() if k.endswith("_mean") or k.endswith("_std")}
        )
    return [by_name[t["name"]] for t in trials]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", required=True, type=Path, help="base TrainConfig YAML")
    parser.add_argument("--grid", nargs="*", default=[], metavar="KEY=V1,V2")
    parser.add_argument("--seeds", nargs="+", type=int, required=True, help="training seeds")
    parser.add_argument("--set", nargs="*", default=[], metavar="KEY=VALUE", help="overrides")
    parser.add_argument("--ray", action="store_true", help="run the trials on Ray Tune")
    parser.add_argument("--ray-address", default=None, help="Ray cluster address (implies --ray)")
    parser.add_argument("--name", default=None, help="sweep name (default: the config's name)")
    args = parser.parse_args(argv)
    from agents.train import TrainConfig

    base = TrainConfig.from_yaml(args.config, args.set)
    import dataclasses

    data = dataclasses.asdict(base)
    trials = trial_configs(data, parse_grid(args.grid), args.seeds)
    for t in trials:
        TrainConfig(**t)  # validate every trial before the first one starts
    rows = run_sweep(trials, ray=args.ray or args.ray_address is not None, address=args.ray_address)
    out = Path(base.out_dir) / f"{args.name or base.name}.sweep.json"
    out.write_text(json.dumps(rows, indent=2))
    for r in rows:
        ret, ops = r["return_mean"], r["openings_mean"]
        print(f"{r['name']}: held-out return {ret:.2f}, openings {ops:.0f}")
    print(f"sweep written to {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
