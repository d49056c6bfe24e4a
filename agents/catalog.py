"""Where a trained agent's files are: a shipped agent by name, or a run folder by path.

An agent is named in one of two ways (``pneumo-env evaluate --policies agent:SPEC``):

* ``NAME`` (letters, digits, ``_ . -``; no path separator, no ``.zip``): a **shipped agent**,
  package data of :mod:`agents` in ``agents/shipped/NAME/`` (read with
  :mod:`importlib.resources`, so a wheel and a checkout hold the same agents). Its folder
  holds ``model.zip``, the frozen resolved ``config.yaml``, ``vecnormalize.pkl`` if it was
  trained with observation normalisation, ``golden.json`` (a recorded evaluation that it
  must reproduce exactly) and ``manifest.json`` (version, source run, SHA-256 of each
  file, checked on every load). ``scripts/ship_agents.py`` builds the set.
* a **path**: a run folder of :mod:`agents.train` (``model.zip`` and ``config.yaml``, plus
  ``vecnormalize.pkl`` if normalised) or a ``.zip`` model inside one (``runs/x/best_model.zip``).
  A run folder in the current directory is written ``./NAME``.

Nothing here imports stable-baselines3; :mod:`agents.policy` turns the files into a policy.
"""

from __future__ import annotations

import hashlib
import json
import re
from dataclasses import dataclass
from importlib import resources
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import Any

import yaml

SHIPPED_DIR = "shipped"
"""Folder of the shipped agents inside the ``agents`` package."""
MODEL = "model.zip"
CONFIG = "config.yaml"
VECNORMALIZE = "vecnormalize.pkl"
MANIFEST = "manifest.json"
GOLDEN = "golden.json"
_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*")


@dataclass(frozen=True)
class AgentFiles:
    """The bytes of an agent, read once (and, for a shipped agent, checked)."""

    spec: str
    """How it was named (a shipped name or a path)."""
    folder: Traversable
    """Its folder: ``agents/shipped/NAME/`` or the run folder."""
    model_file: str
    """The model's location, for messages."""
    model: bytes
    """The SB3 ``.zip``."""
    config: dict[str, Any]
    """Its resolved training config (``config.yaml``)."""
    vecnormalize: bytes | None
    """The pickled ``VecNormalize`` statistics, if it was trained with them."""
    label: str
    """Run name, with the model file's stem appended for a model other than ``model.zip``."""
    manifest: dict[str, Any] | None
    """``manifest.json`` of a shipped agent; None for a run folder."""


def shipped_root() -> Traversable:
    """``agents/shipped/``, wherever the package is installed."""
    return resources.files("agents").joinpath(SHIPPED_DIR)


def shipped_names() -> list[str]:
    """The names of the shipped agents (folders with a ``manifest.json``), sorted."""
    root = shipped_root()
    if not root.is_dir():
        return []
    return sorted(d.name for d in root.iterdir() if d.joinpath(MANIFEST).is_file())


def is_name(spec: str | Path) -> bool:
    """True if ``spec`` names a shipped agent rather than a path."""
    if isinstance(spec, Path):
        return False
    return bool(_NAME.fullmatch(spec)) and not spec.endswith(".zip") and spec not in (".", "..")


def folder(spec: str | Path) -> Traversable:
    """The folder of an agent (shipped or run folder) without reading its model."""
    if is_name(spec):
        return _shipped_folder(str(spec))
    path = Path(spec)
    return path.parent if path.suffix == ".zip" else path


def locate(spec: str | Path) -> AgentFiles:
    """Read the files of the agent ``spec`` (see the module docstring).

    Raises:
        ValueError: unknown shipped name; a shipped file whose SHA-256 differs from its
            manifest (corrupt); a config that is not a YAML mapping.
        FileNotFoundError: a missing model, config or manifest (the message names it).
    """
    if is_name(spec):
        return _locate_shipped(str(spec))
    return _locate_run(Path(spec))


def _shipped_folder(name: str) -> Traversable:
    d = shipped_root().joinpath(name)
    if not d.is_dir():
        raise ValueError(
            f"no shipped agent named {name!r}; shipped: {shipped_names()} (a run folder is "
            f"given as a path, e.g. ./{name} or runs/{name})"
        )
    return d


def _read(file: Traversable, what: str) -> bytes:
    if not file.is_file():
        raise FileNotFoundError(f"{what} not found: {file}")
    return file.read_bytes()


def _config(file: Traversable) -> dict[str, Any]:
    try:
        cfg = yaml.safe_load(_read(file, "agent config"))
    except yaml.YAMLError as err:
        raise ValueError(f"{file}: not valid YAML ({err})") from None
    if not isinstance(cfg, dict):
        raise ValueError(f"{file}: expected a mapping (the resolved TrainConfig)")
    return cfg


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _locate_shipped(name: str) -> AgentFiles:
    d = _shipped_folder(name)
    manifest = json.loads(_read(d.joinpath(MANIFEST), "shipped agent manifest"))
    digests: dict[str, str] = manifest["files"]
    blobs: dict[str, bytes] = {}
    for fname in (MODEL, CONFIG, VECNORMALIZE):
        if fname not in digests:
            if fname != VECNORMALIZE:
                raise ValueError(f"{d.joinpath(MANIFEST)}: lists no {fname}")
            continue
        blobs[fname] = _read(d.joinpath(fname), f"shipped agent {name!r} file")
        if sha256(blobs[fname]) != digests[fname]:
            raise ValueError(
                f"{d.joinpath(fname)}: SHA-256 differs from {MANIFEST} (corrupt or edited; "
                "re-ship with scripts/ship_agents.py)"
            )
    cfg = _config(d.joinpath(CONFIG))
    return AgentFiles(
        spec=name,
        folder=d,
        model_file=str(d.joinpath(MODEL)),
        model=blobs[MODEL],
        config=cfg,
        vecnormalize=blobs.get(VECNORMALIZE),
        label=str(cfg.get("name", name)),
        manifest=manifest,
    )


def _locate_run(path: Path) -> AgentFiles:
    if path.suffix == ".zip":
        model_file, run_dir = path, path.parent
    else:
        model_file, run_dir = path / MODEL, path
    if not model_file.is_file():
        raise FileNotFoundError(f"no trained model at {model_file}")
    cfg = _config(run_dir / CONFIG)
    vecnorm = run_dir / VECNORMALIZE
    label = str(cfg.get("name", run_dir.name))
    if model_file.name != MODEL:
        label += f", {model_file.stem}"
    return AgentFiles(
        spec=str(path),
        folder=run_dir,
        model_file=str(model_file),
        model=model_file.read_bytes(),
        config=cfg,
        vecnormalize=vecnorm.read_bytes() if vecnorm.is_file() else None,
        label=label,
        manifest=None,
    )
