"""What produced a result: the package version and the git revision, recorded beside it."""

from __future__ import annotations

import subprocess
from pathlib import Path


def package_version() -> str:
    """The installed pneumo-env version ("unknown" for a bare checkout on ``sys.path``)."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("pneumo-env")
    except PackageNotFoundError:  # pragma: no cover - depends on the install
        return "unknown"


def git_revision() -> str:
    """The git revision of the source tree this package runs from ("unknown" outside one,
    e.g. an installed wheel)."""
    try:
        out = subprocess.run(
            ["git", "rev-parse", "HEAD"],
            capture_output=True,
            text=True,
            cwd=Path(__file__).parent,
            timeout=5,
        )
        return out.stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"
