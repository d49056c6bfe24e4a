"""numba's cache never stops the package: read-only installs and corrupt cache files.

Each test copies the package to a temporary folder and runs ``gymnasium.make`` plus one
step in a fresh interpreter (``PYTHONPATH`` = the copy), so the kernels compile against a
cache the test controls. How "read-only" is produced:

* **for real**, when possible: the copy is made unwritable and HOME points at a folder
  that does not exist; as a non-root user ``chmod`` does this; as root (where ``chmod``
  does not stop writes) the child runs as the unprivileged user ``nobody`` through
  ``setpriv`` (skipped if that is not possible);
* **simulated**, always: ``NUMBA_CACHE_LOCATOR_CLASSES=UserProvidedCacheLocator`` with
  ``NUMBA_CACHE_DIR`` below a regular file, so numba has no usable cache folder even as root,
  which is the "no locator available" state of the read-only install.

The cold compiles make these tests take a while (about 10 s of CPU each).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "pneumo_env"
PROBE = """
import warnings
warnings.simplefilter("always")  # every warning issued is printed: "once" is our doing
import numpy as np, gymnasium as gym
import pneumo_env
assert pneumo_env.__file__.startswith({root!r}), pneumo_env.__file__
env = gym.make("PneumoActuator-v0")
env.reset(seed=0)
obs, *_ = env.step(np.zeros(1, np.float32))
assert np.all(np.isfinite(obs))
print("OK")
"""

pytestmark = pytest.mark.slow


def _copy_package(root: Path, with_cache: bool = False) -> Path:
    site = root / "site"
    ignore = None if with_cache else shutil.ignore_patterns("__pycache__")
    shutil.copytree(PACKAGE, site / "pneumo_env", ignore=ignore)
    (root / "probe.py").write_text(PROBE.format(root=str(site)))
    return site


def _env(site: Path, **extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "XDG_"))}
    env.update(PYTHONPATH=str(site), **extra)
    return env


def _run(root: Path, env: dict[str, str], user: list[str] | None = None):
    cmd = [*(user or []), sys.executable, str(root / "probe.py")]
    return subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=root, timeout=900)


def _cache_warnings(stderr: str) -> list[str]:
    return [line for line in stderr.splitlines() if "NumbaCacheWarning" in line]


def _make_read_only(path: Path) -> None:
    for p in [path, *path.rglob("*")]:
        p.chmod(0o555 if p.is_dir() else 0o444)


def _unprivileged() -> list[str] | None:
    """How to run the child unprivileged (root only), or None if impossible."""
    setpriv = shutil.which("setpriv")
    if setpriv is None:
        return None
    cmd = [setpriv, "--reuid=65534", "--regid=65534", "--clear-groups"]
    probe = subprocess.run(
        [*cmd, sys.executable, "-c", "import numba, gymnasium"], capture_output=True
    )
    return cmd if probe.returncode == 0 else None


@pytest.fixture
def world_dir():
    """A temporary folder every user can enter (pytest's tmp_path is private to its user)."""
    root = Path(tempfile.mkdtemp(prefix="pneumo-ro-"))
    root.chmod(0o755)
    yield root
    for p in [root, *root.rglob("*")]:
        if not p.is_symlink():
            p.chmod(0o755 if p.is_dir() else 0o644)
    shutil.rmtree(root, ignore_errors=True)


def test_read_only_install_falls_back_to_a_private_cache(world_dir):
    site = _copy_package(world_dir)
    tmp = world_dir / "tmp"
    tmp.mkdir()
    tmp.chmod(0o1777)
    _make_read_only(site)
    user = None
    if os.geteuid() == 0:
        user = _unprivileged()
        if user is None:
            pytest.skip("running as root without a way to drop privileges (setpriv, nobody)")
    env = _env(site, HOME=str(world_dir / "no_home"), TMPDIR=str(tmp))
    res = _run(world_dir, env, user)
    assert res.returncode == 0 and "OK" in res.stdout, res.stderr[-3000:]
    warned = _cache_warnings(res.stderr)
    assert len(warned) == 1 and "caching compiled kernels in" in warned[0], res.stderr[-3000:]
    cached = list(tmp.glob("pneumo-env-numba-cache-*/*/*.nbi"))
    assert cached, "nothing was cached in the fallback folder"


def test_no_cache_folder_at_all_compiles_without_a_cache(tmp_path):
    site = _copy_package(tmp_path)
    (tmp_path / "a_file").write_text("not a folder")
    env = _env(
        site,
        NUMBA_CACHE_LOCATOR_CLASSES="UserProvidedCacheLocator",
        NUMBA_CACHE_DIR=str(tmp_path / "a_file" / "cache"),
    )
    res = _run(tmp_path, env)
    assert res.returncode == 0 and "OK" in res.stdout, res.stderr[-3000:]
    warned = _cache_warnings(res.stderr)
    assert len(warned) == 1 and "compiling without a cache" in warned[0], res.stderr[-3000:]


def test_corrupt_cache_entries_are_recompiled_with_one_warning(tmp_path):
    site = _copy_package(tmp_path, with_cache=True)
    first = _run(tmp_path, _env(site))  # fills (or reuses) the copy's cache
    assert first.returncode == 0, first.stderr[-3000:]
    package = site / "pneumo_env"  # every entry: the env loads its fused engine kernel's
    index = sorted(package.rglob("__pycache__/*.nbi"))
    data = sorted(package.rglob("__pycache__/*.nbc"))
    assert index and data
    for f in index + data:
        f.write_bytes(b"\x80\x04garbage: not a pickle")
    res = _run(tmp_path, _env(site))
    assert res.returncode == 0 and "OK" in res.stdout, res.stderr[-3000:]
    warned = _cache_warnings(res.stderr)
    assert len(warned) == 1 and "unreadable numba cache entry" in warned[0], res.stderr[-3000:]
    again = _run(tmp_path, _env(site))  # the entries were rewritten: silent now
    assert again.returncode == 0 and _cache_warnings(again.stderr) == [], again.stderr[-3000:]
