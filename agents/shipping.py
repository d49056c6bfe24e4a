"""Build the shipped agents (``agents/shipped/<name>/``) and check them against their record.

:func:`ship` copies a run folder's model (and ``vecnormalize.pkl``) into the shipped set,
writes the run's config **frozen** (a residual agent's base controller with every field of
its config, so a later retune of ``baselines/configs/<base>.yaml`` cannot change the shipped
agent), records a golden evaluation and writes the manifest. :func:`verify` replays the
golden evaluation with the recorded actions applied (teacher forcing): the agent must give
each recorded action again, to :data:`ACTION_ATOL`, and the plant must give the recorded
positions, to :data:`POSITION_ATOL`.

The golden evaluation: :data:`GOLDEN_STEPS` periods of :data:`GOLDEN_ENV_ID` from
``reset(seed=GOLDEN_SEED)`` with the agent's own observation options, through the
evaluation harness (:func:`pneumo_env.evaluation.runner.run_episode`). It pins the model,
the normalisation, the base controller *and* the env: a deliberate change to the plant or
the env that moves these trajectories needs a re-ship (one command,
``python scripts/ship_agents.py``), which the diff of ``golden.json`` then shows.

Why the replay applies the recorded actions instead of the agent's own: torch's float32
kernels round differently on different CPUs (AVX2 against AVX-512: 3e-8 in the first
action), and a closed loop of on/off valves can turn such a difference into a different
pulse a few periods later (replaying the records of 2026-12 on another CPU, the actions of
8 of 11 agents parted by 0.01-1.2 within 400 periods). Driven by the recorded actions, the
observations are the recorded ones, so the agent's answer to each differs from the record
by float32 rounding only, and the float64 plant repeats its positions.
"""

from __future__ import annotations

import copy
import json
import shutil
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from agents import catalog

GOLDEN_ENV_ID = "PneumoActuatorRandomized-v1"
"""Random reference steps on a randomised plant: every part of the policy is exercised."""
GOLDEN_SEED = 0
GOLDEN_STEPS = 400
"""PWM periods (8 s) of the golden evaluation."""
ACTION_ATOL = 1e-5
"""Largest difference [duty] between a replayed and a recorded action: float32 rounding of
the network on another CPU (the ONNX export's tolerance, tests/agents/test_export.py)."""
POSITION_ATOL = 1e-9
"""Largest difference [fraction of stroke] between replayed and recorded positions: the
plant is float64 and sees the recorded actions bit for bit, so only a change of the plant or
the env (or of its float64 arithmetic) moves them."""
EXTRA_FILES = ("learning_curve.csv", "final_eval.json")
"""Training records copied beside the model when present (for ``agents.evaluate``'s curves)."""
SCORES = "suite_scores.json"
"""The agent's scores on the benchmark suite's TEST split, from the committed scoreboard."""


def freeze_config(cfg: dict[str, Any]) -> dict[str, Any]:
    """A run's resolved config with its residual base controller's config filled in."""
    from agents.residual import ResidualConfig

    frozen = copy.deepcopy(cfg)
    if frozen.get("residual") is not None:
        frozen["residual"] = ResidualConfig.from_dict(frozen["residual"]).frozen()
    return frozen


def record_golden(policy: Any) -> dict[str, Any]:
    """The golden evaluation of ``policy`` (see the module docstring) as plain data."""
    from pneumo_env.evaluation.runner import run_episode

    tr = run_episode(policy, GOLDEN_ENV_ID, seed=GOLDEN_SEED, n_steps=GOLDEN_STEPS)
    return {
        "env_id": GOLDEN_ENV_ID,
        "env_kwargs": dict(getattr(policy, "env_kwargs", {})),
        "seed": GOLDEN_SEED,
        "steps": GOLDEN_STEPS,
        "action": [float(v) for v in tr.action],
        "position": [float(v) for v in tr.position],
    }


class _Replay:
    """``policy`` asked at every period, the recorded action applied (teacher forcing)."""

    def __init__(self, policy: Any, actions: list[float]) -> None:
        self.policy, self.actions, self.answers = policy, actions, []
        self.env_kwargs = dict(getattr(policy, "env_kwargs", {}))
        for hook in ("observe", "bind", "reset"):
            if hasattr(policy, hook):
                setattr(self, hook, getattr(policy, hook))

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        action, state = self.policy.predict(obs, state, episode_start, deterministic)
        action = np.asarray(action)
        self.answers.append(float(action.reshape(-1)[0]))  # period len(answers)
        return np.full(action.shape, self.actions[len(self.answers)], dtype=action.dtype), state


def compare_golden(policy: Any, golden: dict[str, Any]) -> None:
    """Raise AssertionError naming the first period where ``policy`` (asked with the
    recorded actions applied) or the plant leaves ``golden`` by more than
    :data:`ACTION_ATOL` / :data:`POSITION_ATOL`."""
    from pneumo_env.evaluation.runner import run_episode

    for key, now in (("env_id", GOLDEN_ENV_ID), ("seed", GOLDEN_SEED), ("steps", GOLDEN_STEPS)):
        if now != golden[key]:
            raise AssertionError(f"golden {key}={golden[key]!r}, now {now!r}")
    env_kwargs = dict(getattr(policy, "env_kwargs", {}))
    if env_kwargs != golden["env_kwargs"]:
        raise AssertionError(f"golden env_kwargs={golden['env_kwargs']!r}, now {env_kwargs!r}")
    for key in ("action", "position"):
        rec = np.asarray(golden[key], dtype=float)
        if rec.shape != (GOLDEN_STEPS + 1,) or not np.isfinite(rec).all():
            k = int(np.argmax(~np.isfinite(rec))) if rec.ndim == 1 else -1
            raise AssertionError(
                f"golden {key} must be {GOLDEN_STEPS + 1} finite numbers "
                f"(shape {rec.shape}, first non-finite at period {k})"
            )
    replay = _Replay(policy, golden["action"])
    tr = run_episode(replay, GOLDEN_ENV_ID, seed=GOLDEN_SEED, n_steps=GOLDEN_STEPS)
    name = getattr(policy, "name", policy)
    for key, now, atol in (
        ("action", [0.0, *replay.answers], ACTION_ATOL),
        ("position", [float(v) for v in tr.position], POSITION_ATOL),
    ):
        a, b = np.asarray(golden[key], dtype=float), np.asarray(now, dtype=float)
        if a.shape != b.shape:
            raise AssertionError(f"{name}: golden {key} has {a.size} periods, now {b.size}")
        bad = ~(np.abs(a - b) <= atol)  # a NaN is a miss
        if bad.any():
            k = int(np.argmax(bad))
            raise AssertionError(
                f"{name}: {key} differs from the golden record by more than {atol:g} first "
                f"at period {k} ({a[k]!r} recorded, {b[k]!r} now)"
            )


def verify(name: str) -> None:
    """Load the shipped agent ``name`` and replay its golden evaluation
    (:func:`compare_golden`)."""
    from agents.policy import SB3Policy

    policy = SB3Policy(name)
    golden = json.loads(policy.files.folder.joinpath(catalog.GOLDEN).read_text())
    compare_golden(policy, golden)


def _dump_yaml(data: dict[str, Any], header: str) -> str:
    return header + yaml.safe_dump(data, sort_keys=False)


def ship(
    run: str | Path, dest: Path, name: str | None = None, command: str = "", source: str = "",
    scores: dict[str, Any] | None = None,
) -> Path:  # fmt: skip
    """Copy the run folder (or ``.zip`` inside one) ``run`` into ``dest/<name>/``.

    Args:
        run: run folder of :mod:`agents.train` or a model ``.zip`` inside one.
        dest: the shipped set's folder (``agents/shipped`` of the checkout).
        name: shipped name (default: the run folder's name).
        command: the command that shipped it (recorded in the manifest).
        source: how to name ``run`` in the records (default: ``run`` as given).
        scores: the agent's benchmark-suite scores (:func:`suite_scores`), written as
            ``suite_scores.json`` (None: none).

    Returns:
        The shipped agent's folder. Its ``version`` is that of the agent it replaces if
        the model, statistics and frozen config are byte-equal, else one more.
    """
    from agents.policy import SB3Policy

    files = catalog.locate(Path(run))
    source = source or str(run)
    name = name or Path(files.folder).name
    if not catalog.is_name(name):
        raise ValueError(f"shipped name {name!r} must match {catalog._NAME.pattern}")
    stage = dest / f".{name}.staging"
    shutil.rmtree(stage, ignore_errors=True)
    stage.mkdir(parents=True)
    (stage / catalog.MODEL).write_bytes(files.model)
    if files.vecnormalize is not None:
        (stage / catalog.VECNORMALIZE).write_bytes(files.vecnormalize)
    header = (
        f"# Frozen by scripts/ship_agents.py from {source}:\n"
        "# the resolved training config, with the residual base controller's full config.\n"
        "# Do not edit (manifest.json pins it).\n"
    )
    (stage / catalog.CONFIG).write_text(_dump_yaml(freeze_config(files.config), header))
    for extra in EXTRA_FILES:
        src = Path(files.folder) / extra
        if src.is_file():
            shutil.copyfile(src, stage / extra)
    if scores is not None:
        (stage / SCORES).write_text(json.dumps(scores, indent=1) + "\n")
    policy = SB3Policy(stage)
    (stage / catalog.GOLDEN).write_text(_golden_text(policy, stage, dest / name))
    digests = {
        f.name: catalog.sha256(f.read_bytes()) for f in sorted(stage.iterdir()) if f.is_file()
    }
    version = 1
    old = dest / name / catalog.MANIFEST
    if old.is_file():
        before = json.loads(old.read_text())
        version = before["version"] + (0 if _same_agent(dest / name, stage, digests) else 1)
    manifest = {
        "name": name,
        "version": version,
        "source": source,
        "command": command,
        "label": policy.name,
        "versions": _versions(),
        "files": digests,
    }
    (stage / catalog.MANIFEST).write_text(json.dumps(manifest, indent=1) + "\n")
    shutil.rmtree(dest / name, ignore_errors=True)
    stage.rename(dest / name)
    return dest / name


def _golden_text(policy: Any, stage: Path, old: Path) -> str:
    """The golden record of the staged agent: the one already shipped under its name if
    the agent is the same (:func:`_same_agent`) and replays it (:func:`compare_golden`), so
    that re-shipping on another CPU leaves ``golden.json`` as it was; else a new recording."""
    if (old / catalog.MANIFEST).is_file() and (old / catalog.GOLDEN).is_file():
        digests = {
            f: catalog.sha256((stage / f).read_bytes())
            for f in (catalog.MODEL, catalog.VECNORMALIZE)
            if (stage / f).is_file()
        }
        if _same_agent(old, stage, digests):
            text = (old / catalog.GOLDEN).read_text()
            try:
                compare_golden(policy, json.loads(text))
                return text
            except AssertionError:
                pass  # the env or the plant changed: record anew
    return json.dumps(record_golden(policy), indent=1) + "\n"


def _same_agent(old: Path, new: Path, digests: dict[str, str]) -> bool:
    """Same model, statistics and frozen config (comments aside): the version stays."""
    before = json.loads((old / catalog.MANIFEST).read_text())["files"]
    if any(before.get(f) != digests.get(f) for f in (catalog.MODEL, catalog.VECNORMALIZE)):
        return False
    config = [yaml.safe_load((d / catalog.CONFIG).read_text()) for d in (old, new)]
    return config[0] == config[1]


def ship_set(
    runs: list[Path], dest: Path, command: str = "", root: Path | None = None,
    names: list[str | None] | None = None, scores: dict[str, dict[str, Any]] | None = None,
) -> list[Path]:  # fmt: skip
    """Ship exactly ``runs`` into ``dest``: agents of other names are removed from it.

    ``names[i]`` (or None) names run ``i``'s shipped agent (default: its folder's name).
    Sources are recorded relative to ``root`` (the checkout) when inside it. ``scores[name]``
    (if any) is that agent's ``suite_scores.json``."""
    given = names or [None] * len(runs)
    names = [
        n or (Path(r).name if Path(r).suffix != ".zip" else Path(r).parent.name)
        for r, n in zip(runs, given, strict=True)
    ]
    if len(set(names)) != len(names):
        raise ValueError(f"two runs would ship under one name: {names}")
    dest.mkdir(parents=True, exist_ok=True)
    out = []
    for run, name in zip(runs, names, strict=True):
        source = str(run)
        if root is not None and Path(run).resolve().is_relative_to(root):
            source = str(Path(run).resolve().relative_to(root))
        out.append(ship(run, dest, name, command, source, (scores or {}).get(name)))
    for d in dest.iterdir():
        if d.is_dir() and d.name not in names:
            shutil.rmtree(d)
    return out


def suite_scores(rows: list[dict[str, str]], policy: str, run: dict[str, Any]) -> dict | None:
    """``policy``'s means on a suite's ``rows.csv`` rows (overall, per family, per plant set:
    mean abs. error [% of stroke] and openings per minute), with the suite run's command and
    revision (``run.json``); None if the rows do not contain ``policy``."""
    import numpy as np

    mine = [r for r in rows if r["policy"] == policy]
    if not mine:
        return None

    def means(sub: list[dict[str, str]]) -> dict[str, float]:
        err = np.mean([float(r["mean_abs_error_pct"]) for r in sub])
        ops = np.mean([float(r["openings_per_min"]) for r in sub])
        return {"mean_abs_error_pct": round(float(err), 4),
                "openings_per_min": round(float(ops), 1), "episodes": len(sub)}  # fmt: skip

    def by(key: str) -> dict[str, dict[str, float]]:
        groups = list(dict.fromkeys(r[key] for r in mine))
        return {g: means([r for r in mine if r[key] == g]) for g in groups}

    return {
        "split": "TEST",
        "seeds": sorted({int(r["seed"]) for r in mine}),
        "evaluated_as": policy,
        "suite_command": run.get("command", ""),
        "suite_git_revision": run.get("git_revision", ""),
        "overall": means(mine),
        "per_family": by("reference"),
        "per_plant_set": by("plant_set"),
    }


def _versions() -> dict[str, str]:
    from importlib.metadata import PackageNotFoundError, version

    out = {}
    for dist in ("stable-baselines3", "torch", "numpy", "gymnasium", "numba"):
        try:
            out[dist] = version(dist)
        except PackageNotFoundError:
            out[dist] = "absent"
    return out
