"""A cached numba kernel is invalid once any kernel source changed (not only its own file)."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path


def test_cached_entries_carry_the_kernel_fingerprint() -> None:
    from pneumo_env._numba_cache import kernel_fingerprint
    from pneumo_env.envs import kernels

    files = kernels.engine_step._cache._cache_file
    stamp = files._source_stamp
    assert isinstance(stamp, tuple) and stamp[1] == kernel_fingerprint()
    assert len(kernel_fingerprint()) == 64


def test_a_changed_callee_invalidates_the_cached_caller(tmp_path) -> None:
    """A package whose caller is cached, then whose callee changes: the old numba would load
    the stale caller; with the fingerprint the caller recompiles and sees the new callee."""
    pkg = tmp_path / "pneumo_env_probe_pkg"
    (pkg / "pneumo_env").mkdir(parents=True)
    real = __import__("pneumo_env._numba_cache", fromlist=["x"]).__file__
    (pkg / "pneumo_env" / "__init__.py").write_text(
        "from pneumo_env import _numba_cache\n_numba_cache.install()\n"
    )
    (pkg / "pneumo_env" / "_numba_cache.py").write_text(Path(real).read_text())
    callee = pkg / "pneumo_env" / "callee.py"
    (pkg / "pneumo_env" / "caller.py").write_text(
        textwrap.dedent("""
        from numba import njit
        from pneumo_env.callee import value

        @njit(cache=True)
        def twice():
            return 2 * value()
    """)
    )
    script = "from pneumo_env.caller import twice; print(twice())"
    env = {
        "PYTHONPATH": str(pkg),
        "NUMBA_CACHE_DIR": str(tmp_path / "cache"),
        "PYTHONDONTWRITEBYTECODE": "1",
    }  # no .pyc: its 1 s mtime stamp could hide the edit
    results = []
    for k in (1, 50):
        callee.write_text(
            f"from numba import njit\n\n@njit(cache=True)\ndef value():\n    return {k}\n"
        )
        out = subprocess.run(
            [sys.executable, "-c", script], env=env, cwd=tmp_path, capture_output=True, text=True
        )
        assert out.returncode == 0, out.stderr
        results.append(out.stdout.strip())
    assert results == ["2", "100"]
