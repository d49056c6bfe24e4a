"""Tune a classic controller on a nominal plant by seeded random search, on TRAIN references.

The tuning references are fixed members of the TRAIN split of the benchmark's reference
families (:data:`TUNING_REFERENCES`, docs/references.md): the benchmark evaluates on TEST
seeds 1000-1999, so nothing tuned here has seen an evaluated reference, and the script refuses
a TEST member (:func:`check_references`). Each reference runs from rest at its first value on
``PneumoDrivingCase-<plant version>``. Objective (lower is better):

    J = Σ_i T_i·MRE_i / Σ_i T_i + w · Σ_i openings_i / Σ_i T_i      (w = --opening-weight)

with MRE_i the mean relative error (4.1) [%] of reference i (normalised by its own largest
value), T_i its duration [s]: the duration-weighted mean error plus w times the openings per
second over all references. The P + feedforward family takes its identified (not tuned) curves
and resistance slopes from ``--feedforward`` (identified on the same plant version).

Usage::

    python scripts/tune_baselines.py pid --samples 100 --refine 30 --seed 0

writes ``baselines/configs/<controller>.yaml`` with the best config, its ``plant_version``
and a ``tuning:`` record (command, seed, samples, references, objective, plant version).
With ``--samples 0 --refine 0`` and no slope grid the ``--start`` config is only evaluated
(and completed with the identified fields): that is how ``resistance_feedforward.yaml`` is
derived from ``gain_scheduled.yaml``.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import warnings
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
import yaml

from baselines import CONTROLLERS, make_config
from pneumo_env.benchmark import get_family, split_of
from pneumo_env.evaluation.metrics import mean_relative_error
from pneumo_env.evaluation.runner import run_episode
from pneumo_env.evaluation.scenarios import cycle_metrics
from pneumo_env.files import atomic_write
from pneumo_env.params import LATEST_PLANT_VERSION, PLANT_VERSIONS

CONFIG_DIR = Path(__file__).resolve().parent.parent / "baselines" / "configs"
"""The tuned configs: package data of ``baselines``, read by :func:`baselines.make_config`."""
FEEDFORWARD_FILE = CONFIG_DIR / "feedforward_nominal.yaml"
DT_S = 0.02
"""Reference sample time = PWM period of the nominal plant [s]."""


class TuningReference(NamedTuple):
    """One tuning reference: member ``seed`` of ``family``, its first ``duration_s`` seconds."""

    family: str
    seed: int
    duration_s: float

    def __str__(self) -> str:
        return f"{self.family}:{self.seed}:{self.duration_s:g}"


TUNING_REFERENCES = (
    TuningReference("driving_thesis", 10_000, 600.0),
    TuningReference("driving_smooth", 10_000, 600.0),
    TuningReference("step_ladder", 10_000, 60.0),
    TuningReference("slow_ramps", 10_000, 60.0),
    TuningReference("sine", 10_000, 60.0),
    TuningReference("chirp", 10_000, 60.0),
    TuningReference("random_walk", 10_000, 60.0),
    TuningReference("end_stop_holds", 10_000, 60.0),
)
"""The default tuning set: TRAIN member 10,000 of every family, the two driving families over
600 s, the six test-signal families over their first 60 s (1560 s in all; 1.7-2.3 s of CPU per
candidate, fuzzy_i the slowest; the driving families take 77 % of the time, as they take two
thirds of the benchmark suite)."""


def parse_reference(text: str) -> TuningReference:
    """``family:seed:duration_s`` (argparse type)."""
    try:
        family, seed, duration = text.split(":")
        ref = TuningReference(family, int(seed), float(duration))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(
            f"reference {text!r} must be family:seed:duration_s, e.g. chirp:10000:60"
        ) from exc
    get_family(ref.family)  # unknown family: ValueError listing the valid ones
    return ref


def check_references(references: tuple[TuningReference, ...]) -> None:
    """Refuse TEST members; warn about members in neither split.

    Raises:
        ValueError: a reference is a TEST member (the benchmark evaluates those).
    """
    for ref in references:
        split = split_of(ref.family, ref.seed)
        if split == "test":
            raise ValueError(
                f"tuning reference {ref} is a TEST member of {ref.family!r} (seeds 1000-1999, "
                "evaluated by the benchmark): tune on TRAIN seeds (10,000 and up)"
            )
        if split is None:
            warnings.warn(
                f"tuning reference {ref} is in neither split of {ref.family!r}; TRAIN seeds "
                "are 10,000 and up",
                UserWarning,
                stacklevel=2,
            )


def reference_samples(ref: TuningReference) -> np.ndarray:
    """The first ``duration_s`` of the member, sampled every PWM period (n + 1 samples)."""
    return get_family(ref.family).reference(ref.seed, round(ref.duration_s / DT_S) + 1, DT_S)


def _integral(rng: np.random.Generator) -> dict[str, float]:
    tol = rng.uniform(0.002, 0.01)
    return {
        "tolerance": tol,
        "outer_limit": rng.uniform(max(0.02, 2 * tol), 0.12),
        "gain_supply": rng.uniform(0.0, 30.0),
        "gain_exhaust": rng.uniform(0.0, 30.0),
    }


def sample(name: str, rng: np.random.Generator) -> dict[str, Any]:
    """One random config (a mapping) for controller ``name``."""
    if name == "pid":
        return {
            "gain_supply": rng.uniform(1.0, 12.0),
            "gain_exhaust": rng.uniform(1.0, 14.0),
            "derivative_time_supply_s": rng.uniform(0.0, 0.06),
            "derivative_time_exhaust_s": rng.uniform(0.0, 0.06),
            "deadband": rng.uniform(0.0, 0.008),
            "integral": _integral(rng),
        }
    if name == "fuzzy_i":
        ez = rng.uniform(0.003, 0.02)
        pk = rng.uniform(ez, 0.04)
        um = rng.uniform(18.0, 40.0)
        return {
            "e_zero": ez,
            "e_medium": (ez / 2, pk, rng.uniform(pk + 0.005, 0.08)),
            "e_big": (pk, rng.uniform(pk + 0.01, 0.12)),
            "y_big": (rng.uniform(0.0, 0.6), 1.0),
            "u_zero": rng.uniform(2.0, 15.0),
            "u_medium": (um - 10, um, um + 10),
            "u_big": (rng.uniform(5.0, 30.0), rng.uniform(60.0, 80.0)),
            "exhaust_output_scale": rng.uniform(0.9, 1.25),
            "integral": _integral(rng),
        }
    base = {
        "feedforward_scale": rng.uniform(0.85, 1.05),
        "gain_supply": rng.uniform(0.5, 10.0),
        "gain_exhaust": rng.uniform(0.5, 10.0),
        "deadband": rng.uniform(0.001, 0.008),
    }
    if name in ("gain_scheduled", "resistance_feedforward"):
        base |= {
            "gain_slope_supply": rng.uniform(-1.5, 1.5),
            "gain_slope_exhaust": rng.uniform(-1.5, 1.5),
        }
    return base  # fmt: skip


FIXED = frozenset(
    (
        "supply_feedforward",
        "exhaust_feedforward",
        "resistance_slope_supply",
        "resistance_slope_exhaust",
        "map_errors",
        "map_positions",
        "e_range",
    )
)
"""Identified (not tuned) fields the local search leaves alone."""
IDENTIFIED = {
    "p_feedforward": ("supply_feedforward", "exhaust_feedforward"),
    "gain_scheduled": ("supply_feedforward", "exhaust_feedforward"),
    "resistance_feedforward": (
        "supply_feedforward",
        "exhaust_feedforward",
        "resistance_slope_supply",
        "resistance_slope_exhaust",
    ),
}
"""Fields each controller takes from the identification file (``--feedforward``)."""


def identified_fields(name: str, path: Path, plant_version: str) -> dict[str, Any]:
    """The identified fields of controller ``name`` from ``path``, checked against the plant.

    Raises:
        ValueError: the file was identified on another plant version (or says none).
    """
    if name not in IDENTIFIED:
        return {}
    data = yaml.safe_load(path.read_text())
    if data.get("plant_version") != plant_version:
        raise ValueError(
            f"{path}: plant_version={data.get('plant_version')!r}, but tuning runs on plant "
            f"{plant_version!r}; re-identify: python scripts/identify_feedforward.py "
            f"--plant-version {plant_version}"
        )
    return {k: data[k] for k in IDENTIFIED[name]}


def perturb(value: Any, rng: np.random.Generator, scale: float) -> Any:
    """Every float leaf times a factor uniform in [1 − scale, 1 + scale] (local search);
    a zero leaf moves by an additive uniform in [−scale, scale] instead."""
    if isinstance(value, dict):
        return {k: v if k in FIXED else perturb(v, rng, scale) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return type(value)(perturb(v, rng, scale) for v in value)
    if isinstance(value, float) and not isinstance(value, bool):
        if value == 0.0:
            return float(rng.uniform(-scale, scale))
        return value * float(rng.uniform(1.0 - scale, 1.0 + scale))
    return value


def score_one(name: str, config: Any, reference: np.ndarray, env_id: str) -> dict[str, float]:
    """(4.1) [%], openings and duration [s] of ``config`` on one reference."""
    policy = CONTROLLERS[name][0](config)
    tr = run_episode(
        policy,
        env_id,
        n_steps=len(reference) - 1,
        env_kwargs=policy.env_kwargs,
        reset_options={"reference": reference, "initial_position": float(reference[0])},
    )
    return {
        "mean_rel_error_pct": 100 * mean_relative_error(tr.reference[1:], tr.position[1:]),
        "openings": float(tr.supply_openings.sum() + tr.exhaust_openings.sum()),
        "duration_s": float(tr.time_s[-1]),
    }


def score(
    name: str,
    config: Any,
    references: dict[TuningReference, np.ndarray],
    opening_weight: float,
    env_id: str,
) -> dict[str, Any]:
    """Objective J (module docstring) and its parts over all ``references``."""
    parts = {str(ref): score_one(name, config, r, env_id) for ref, r in references.items()}
    total_s = sum(p["duration_s"] for p in parts.values())
    mre = sum(p["mean_rel_error_pct"] * p["duration_s"] for p in parts.values()) / total_s
    rate = sum(p["openings"] for p in parts.values()) / total_s
    per_reference = {
        k: {"mean_rel_error_pct": p["mean_rel_error_pct"], "openings": int(p["openings"])}
        for k, p in parts.items()
    }
    return {
        "objective": float(mre + opening_weight * rate),
        "mean_rel_error_pct": float(mre),
        "openings_per_s": float(rate),
        "per_reference": per_reference,
    }


def _brief(s: dict[str, Any]) -> dict[str, float]:
    return {k: round(s[k], 5) for k in ("objective", "mean_rel_error_pct", "openings_per_s")}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("controller", choices=sorted(CONTROLLERS))
    p.add_argument("--samples", type=int, default=80)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--refine", type=int, default=0, help="local perturbations of the best")
    p.add_argument(
        "--slope-grid",
        type=float,
        nargs="*",
        default=None,
        help="gain_scheduled: try every (a_sup, a_exh) pair of these slopes",
    )
    p.add_argument("--start", type=Path, default=None, help="YAML config to start from")
    p.add_argument("--opening-weight", type=float, default=0.05)
    p.add_argument(
        "--plant-version",
        choices=PLANT_VERSIONS,
        default=LATEST_PLANT_VERSION,
        help="nominal plant to tune on (env PneumoDrivingCase-<version>) (default: %(default)s)",
    )
    p.add_argument(
        "--reference",
        type=parse_reference,
        action="append",
        default=None,
        metavar="FAMILY:SEED:DURATION_S",
        help="tuning reference (repeatable; default: TUNING_REFERENCES); TEST seeds refused",
    )
    p.add_argument("--feedforward", type=Path, default=FEEDFORWARD_FILE,
                   help="identified feedforward curves and resistance slopes")  # fmt: skip
    p.add_argument("--out", type=Path, default=None)
    p.add_argument(
        "--evaluate",
        type=Path,
        default=None,
        metavar="YAML",
        help="only score this config as it is (no search, nothing written)",
    )
    p.add_argument(
        "--driving-case",
        action="store_true",
        help="with --evaluate: also run the 1800 s PneumoDrivingCase-<version>",
    )
    args = p.parse_args(argv)
    refs = tuple(args.reference or TUNING_REFERENCES)
    try:
        check_references(refs)
    except ValueError as exc:
        p.error(str(exc))
    references = {ref: reference_samples(ref) for ref in refs}
    env_id = f"PneumoDrivingCase-{args.plant_version}"
    if args.evaluate is not None:
        return evaluate(args, references, env_id)
    fixed = identified_fields(args.controller, args.feedforward, args.plant_version)
    rng = np.random.default_rng(args.seed)
    start = {} if args.start is None else {
        k: v for k, v in yaml.safe_load(args.start.read_text()).items()
        if k not in ("tuning", "identification", "plant_version")}  # fmt: skip
    best_cfg = make_config(args.controller, start | fixed)
    best = score(args.controller, best_cfg, references, args.opening_weight, env_id)
    print("start", _brief(best), flush=True)
    for i in range(args.samples):
        try:
            cfg = make_config(args.controller, sample(args.controller, rng) | fixed)
        except ValueError as exc:
            print(i, "invalid", exc)
            continue
        s = score(args.controller, cfg, references, args.opening_weight, env_id)
        if s["objective"] < best["objective"]:
            best, best_cfg = s, cfg
            print(i, "best", _brief(s), flush=True)
    for a_sup in args.slope_grid or ():
        for a_exh in args.slope_grid:
            base = dataclasses.asdict(best_cfg)
            cfg = make_config(
                args.controller, base | {"gain_slope_supply": a_sup, "gain_slope_exhaust": a_exh}
            )
            s = score(args.controller, cfg, references, args.opening_weight, env_id)
            if s["objective"] < best["objective"]:
                best, best_cfg = s, cfg
                print("slopes", a_sup, a_exh, "best", _brief(s), flush=True)
    for i in range(args.refine):
        scale = 0.2 * (1.0 - i / max(1, args.refine)) + 0.03
        try:
            cfg = make_config(args.controller, perturb(dataclasses.asdict(best_cfg), rng, scale))
        except ValueError:
            continue
        s = score(args.controller, cfg, references, args.opening_weight, env_id)
        if s["objective"] < best["objective"]:
            best, best_cfg = s, cfg
            print("refine", i, "best", _brief(s), flush=True)
    command = " ".join(
        ["python scripts/tune_baselines.py", *(sys.argv[1:] if argv is None else argv)]
    )
    searched = args.samples > 0 or args.refine > 0 or bool(args.slope_grid)
    # Config values are written at full precision (YAML round-trips a float exactly): the
    # objective is rough at the 1e-5 level (openings are counts), so a rounded config would
    # no longer be the one scored.
    data = {"plant_version": args.plant_version, **_plain(dataclasses.asdict(best_cfg), None)}
    data["tuning"] = {"command": command, "script": "scripts/tune_baselines.py",
                      "plant_version": args.plant_version, "env_id": env_id,
                      "seed": args.seed, "samples": args.samples, "refine": args.refine,
                      "slope_grid": args.slope_grid,
                      "start": _repo_path(args.start) if args.start else "defaults",
                      "identified": _repo_path(args.feedforward) if fixed else None,
                      "opening_weight": args.opening_weight,
                      "references": [{"family": r.family, "seed": r.seed,
                                      "split": split_of(r.family, r.seed),
                                      "duration_s": r.duration_s} for r in refs],
                      **best}  # fmt: skip
    out = args.out or CONFIG_DIR / f"{args.controller}.yaml"
    with atomic_write(out) as fh:
        verb = "Tuned" if searched else "Evaluated (not tuned)"
        fh.write(f"# {verb} {args.controller} on nominal plant {args.plant_version} ({env_id}),\n"
                 "# on the references under tuning.references (split recorded per reference):\n"
                 f"# {command}\n")  # fmt: skip
        data["tuning"] = _plain(data["tuning"])
        yaml.safe_dump(data, fh, sort_keys=False, width=100)
    print("wrote", out, _brief(best))
    return 0


def evaluate(
    args: argparse.Namespace, references: dict[TuningReference, np.ndarray], env_id: str
) -> int:
    """``--evaluate``: print the objective of a config file (and its driving-case figures)."""
    cfg = make_config(args.controller, args.evaluate)
    s = score(args.controller, cfg, references, args.opening_weight, env_id)
    out = {"controller": args.controller, "config": str(args.evaluate), "env_id": env_id, **s}
    if args.driving_case:
        policy = CONTROLLERS[args.controller][0](cfg)
        m = cycle_metrics(run_episode(policy, env_id))
        out["driving_case_1800s"] = {
            k: m[k] for k in ("mean_rel_error_pct", "openings_supply", "openings_exhaust",
                              "openings_total")}  # fmt: skip
    print(json.dumps(_plain(out)))
    return 0


def _repo_path(path: Path) -> str:
    """``path`` relative to the repository if it lies inside it (for the record)."""
    try:
        return str(path.resolve().relative_to(CONFIG_DIR.parents[1]))
    except ValueError:
        return str(path)


def _plain(value: Any, digits: int | None = 5) -> Any:
    """Plain YAML/JSON data; floats rounded to ``digits`` (None: full precision)."""
    if isinstance(value, dict):
        return {str(k): _plain(v, digits) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v, digits) for v in value]
    if isinstance(value, (np.floating, float)):
        return float(value) if digits is None else round(float(value), digits)
    if isinstance(value, np.integer):
        return int(value)
    return value


if __name__ == "__main__":
    raise SystemExit(main())
