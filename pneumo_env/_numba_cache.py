"""numba's on-disk cache must never stop pneumo_env from importing or running.

Every kernel is ``@njit(cache=True)``. Out of the box numba (0.60-0.68,
``numba/core/caching.py``) picks the first usable cache folder of: ``NUMBA_CACHE_DIR``, the
``__pycache__`` beside the source file, the user cache folder (``~/.cache/numba``). With
none writable (a root-owned site-packages and no writable HOME) decorating a kernel raises
``RuntimeError: cannot cache function ...: no locator available``; a corrupt cache file
(an interrupted write, a full disk) raises an ``UnpicklingError`` on every start until it is
deleted.

:func:`install` (called by ``pneumo_env/__init__.py`` before any kernel module is imported)
hooks ``Dispatcher.enable_caching`` for pneumo_env's own kernels only (other packages'
functions keep numba's behaviour) and gives them a cache that

* tries numba's folders first, then a private per-user folder in the temp directory,
  ``<tmp>/pneumo-env-numba-cache-<uid>`` (created 0700; not used unless it is a folder
  owned by this user and writable by nobody else, since numba's cache files are pickles),
  with one warning; with no usable folder at all it compiles without a cache, with one
  warning (every start then recompiles, about 10 s of CPU);
* treats an unreadable or corrupt entry as a miss: one warning, the index is rewritten and
  the kernel recompiled (and the new entry saved over the corrupt one);
* turns a failed write (full disk, permissions) into one warning and no cache.

and whose entries are valid only for the exact kernel sources they were compiled from:
numba checks the modification stamp of a cached function's *own* file only, so a cached
caller (the env's ``engine_step``, the oracle's search) would keep an inlined copy of an
older ``step_period`` after the integrator changed — silently wrong numbers after an upgrade
or an edit. :func:`kernel_fingerprint` (a SHA-256 of every ``.py`` file of pneumo_env,
baselines and agents that defines a numba kernel) is added to each entry's stamp, so any
change to any kernel source invalidates every cached kernel.

The warnings are :class:`NumbaCacheWarning` (a ``UserWarning``); set ``NUMBA_CACHE_DIR`` to
choose the folder (``docs/robustness.md``).
"""

from __future__ import annotations

import os
import stat
import tempfile
import warnings
from pathlib import Path
from typing import Any

PACKAGE = "pneumo_env"
KERNEL_PACKAGES = ("pneumo_env", "baselines", "agents")
"""The packages whose numba kernels get the guarded, fingerprinted cache."""
_warned: set[str] = set()
_fingerprint: list[str] = []


def kernel_fingerprint() -> str:
    """SHA-256 over the sources of every module of :data:`KERNEL_PACKAGES` that uses numba
    (computed once per process)."""
    if not _fingerprint:
        import hashlib
        import importlib.util

        digest = hashlib.sha256()
        for name in KERNEL_PACKAGES:
            spec = importlib.util.find_spec(name)
            if spec is None or not spec.submodule_search_locations:
                continue
            for root in spec.submodule_search_locations:
                for path in sorted(Path(root).rglob("*.py")):
                    data = path.read_bytes()
                    if b"numba" in data:
                        digest.update(str(path.relative_to(root)).encode() + b"\0" + data)
        _fingerprint.append(digest.hexdigest())
    return _fingerprint[0]


class NumbaCacheWarning(UserWarning):
    """numba's cache could not be used as usual; pneumo_env fell back (see the message)."""


def _warn_once(key: str, message: str) -> None:
    if key not in _warned:
        _warned.add(key)
        warnings.warn(message, NumbaCacheWarning, stacklevel=4)


def fallback_cache_dir() -> Path | None:
    """The private per-user cache folder in the temp directory, or None if unusable."""
    uid = os.getuid() if hasattr(os, "getuid") else None
    user = uid if uid is not None else os.environ.get("USERNAME", "user")
    path = Path(tempfile.gettempdir()) / f"pneumo-env-numba-cache-{user}"
    try:
        path.mkdir(mode=0o700, exist_ok=True)
        st = os.lstat(path)
        if not stat.S_ISDIR(st.st_mode) or (uid is not None and st.st_uid != uid):
            return None
        if st.st_mode & (stat.S_IWGRP | stat.S_IWOTH):
            return None
        fd, probe = tempfile.mkstemp(dir=path)
        os.close(fd)
        os.unlink(probe)
    except OSError:
        return None
    return path


def _is_ours(py_func: Any) -> bool:
    module = str(getattr(py_func, "__module__", "") or "")
    return any(module == p or module.startswith(p + ".") for p in KERNEL_PACKAGES)


def install() -> None:
    """Hook numba's caching for pneumo_env's kernels (idempotent; a no-op without numba or
    if numba's internals differ from what this module knows)."""
    try:
        from numba.core import caching, dispatcher
    except ImportError:  # pragma: no cover - numba is a dependency
        return
    original = dispatcher.Dispatcher.enable_caching
    if getattr(original, "_pneumo_env_hook", False):
        return
    needed = ("FunctionCache", "CompileResultCacheImpl", "NullCache", "_CacheLocator")
    if not all(hasattr(caching, n) for n in needed) or not hasattr(
        caching, "_SourceFileBackedLocatorMixin"
    ):
        return

    class FallbackLocator(caching._SourceFileBackedLocatorMixin, caching._CacheLocator):
        """The per-user temp folder (:func:`fallback_cache_dir`), after numba's own."""

        def __init__(self, py_func: Any, py_file: str) -> None:
            self._py_file = py_file
            self._lineno = py_func.__code__.co_firstlineno
            root = fallback_cache_dir()
            if root is None:
                raise OSError("no private temp folder")
            self._cache_path = str(root / self.get_suitable_cache_subpath(py_file))

        def get_cache_path(self) -> str:
            return self._cache_path

        @classmethod
        def from_function(cls, py_func: Any, py_file: str) -> Any:
            if not os.path.exists(py_file):
                return None
            try:
                locator = cls(py_func, py_file)
                locator.ensure_cache_path()
            except OSError:
                return None
            return locator

    class Impl(caching.CompileResultCacheImpl):
        _locator_classes = [*caching.CompileResultCacheImpl._locator_classes, FallbackLocator]

    class GuardedCache(caching.FunctionCache):
        """numba's FunctionCache whose read and write failures are cache misses."""

        _impl_class = Impl

        def load_overload(self, sig: Any, target_context: Any) -> Any:
            try:
                return super().load_overload(sig, target_context)
            except Exception as exc:  # any unreadable entry: recompile instead
                _warn_once(
                    "corrupt",
                    f"pneumo_env: ignored an unreadable numba cache entry in {self.cache_path} "
                    f"({type(exc).__name__}: {exc}); recompiling (the entry is rewritten)",
                )
                try:
                    self.flush()  # an empty index: the recompiled entry replaces the bad one
                except Exception:
                    self.disable()
                return None

        def save_overload(self, sig: Any, data: Any) -> None:
            try:
                super().save_overload(sig, data)
            except Exception as exc:
                _warn_once(
                    "save",
                    f"pneumo_env: cannot write numba's cache in {self.cache_path} "
                    f"({type(exc).__name__}: {exc}); continuing without a cache",
                )
                self.disable()

    def enable_caching(self: Any) -> None:
        if not _is_ours(self.py_func):
            return original(self)
        try:
            self._cache = GuardedCache(self.py_func)
            files = self._cache._cache_file  # numba's IndexDataCacheFile
            files._source_stamp = (files._source_stamp, kernel_fingerprint())
        except Exception as exc:  # numba: "no locator available"
            _warn_once(
                "none",
                f"pneumo_env: no writable folder for numba's cache ({exc}); compiling without "
                "a cache (every start recompiles). Set NUMBA_CACHE_DIR to a writable folder.",
            )
            self._cache = caching.NullCache()
            return None
        if isinstance(self._cache._impl.locator, FallbackLocator):
            _warn_once(
                "fallback",
                "pneumo_env: cannot write numba's cache beside the package "
                f"({Path(__file__).parent}) or in the user cache folder; caching compiled "
                f"kernels in {fallback_cache_dir()}. Set NUMBA_CACHE_DIR to choose the folder.",
            )
        return None

    enable_caching._pneumo_env_hook = True  # type: ignore[attr-defined]
    dispatcher.Dispatcher.enable_caching = enable_caching
