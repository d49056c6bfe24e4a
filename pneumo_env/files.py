"""Reading and writing files safely: text input with clear errors, atomic output.

Input: :func:`read_text` reads a UTF-8 text file (a byte-order mark, as Excel writes it, is
dropped) and turns every way it can fail into one :class:`~pneumo_env.errors.UserError`
that names the file: missing, a directory, unreadable, binary or not UTF-8.

Output: every file the package writes goes through :func:`atomic_path` (or its wrappers
:func:`atomic_write`, :func:`write_text`, :func:`savefig`): the content is written to a
temporary file in the same directory and moved over the target with ``os.replace`` only
once it is complete, so a full disk, a crash or Ctrl-C never leaves a truncated file that a
later step would load as if it were whole. :func:`ensure_writable_dir` checks an output
folder before long work starts.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any

from pneumo_env.errors import UserError

__all__ = [
    "atomic_path",
    "atomic_write",
    "ensure_writable_dir",
    "read_text",
    "remove_stale",
    "savefig",
    "write_text",
]

_SNIFF_BYTES = 8192


def _os_reason(exc: OSError) -> str:
    return exc.strerror or type(exc).__name__


def read_text(path: str | Path, what: str = "text file") -> str:
    """The content of UTF-8 text file ``path`` (a leading byte-order mark removed).

    Args:
        path: the file.
        what: what the file should be, for messages (``"bench log CSV"``).

    Raises:
        UserError: missing, a directory, unreadable, binary (a NUL byte) or not UTF-8; the
            message names the file and what was expected.
    """
    try:
        raw = Path(path).read_bytes()
    except IsADirectoryError:
        raise UserError(f"{path}: is a directory, expected a {what}") from None
    except OSError as exc:
        raise UserError(f"{path}: cannot read the {what}: {_os_reason(exc)}") from None
    if b"\x00" in raw[:_SNIFF_BYTES]:
        raise UserError(f"{path}: binary file (contains NUL bytes), expected a {what}")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise UserError(
            f"{path}: not a UTF-8 text file (byte 0x{raw[exc.start]:02x} at offset "
            f"{exc.start}), expected a {what}"
        ) from None
    return text


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """A temporary path beside ``path``; moved onto ``path`` if the block completes.

    The temporary name keeps the suffix of ``path`` (so ``savefig`` infers the format and
    SB3's ``save`` adds no ``.zip``). On any exception the temporary file is removed and
    ``path`` is left as it was.

    Yields:
        The temporary path to write.
    """
    path = Path(path)
    if path.exists() and not path.is_file() and not path.is_dir():
        yield path  # a device or a pipe (/dev/null, /dev/stdout): write it in place
        return
    tmp = path.parent / f".{path.name}.{uuid.uuid4().hex[:12]}.tmp{path.suffix}"
    os.close(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666))  # umask applies
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise


@contextlib.contextmanager
def atomic_write(path: str | Path, mode: str = "w", **kwargs: Any) -> Iterator[IO[Any]]:
    """``open(path, mode)`` that replaces ``path`` only when the block completes.

    Args:
        path: the target file.
        mode: ``"w"`` (text, UTF-8 unless ``encoding`` is given) or ``"wb"``.
        **kwargs: passed to ``open`` (e.g. ``newline=""`` for CSV).

    Yields:
        The open file.
    """
    if "b" not in mode:
        kwargs.setdefault("encoding", "utf-8")
    with atomic_path(path) as tmp, open(tmp, mode, **kwargs) as fh:
        yield fh
        fh.flush()
        os.fsync(fh.fileno())


def write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` to ``path`` atomically (UTF-8); returns ``Path(path)``."""
    with atomic_write(path) as fh:
        fh.write(text)
    return Path(path)


def savefig(fig: Any, path: str | Path, **kwargs: Any) -> Path:
    """``fig.savefig(path, **kwargs)`` atomically; returns ``Path(path)``."""
    with atomic_path(path) as tmp:
        fig.savefig(tmp, **kwargs)
    return Path(path)


def ensure_writable_dir(path: str | Path, what: str = "output folder") -> Path:
    """Create folder ``path`` if needed and check that a file can be written into it.

    Call it before long work, so that an unwritable output fails at once rather than after
    the work.

    Raises:
        UserError: the folder cannot be created or written (the message names it).
    """
    path = Path(path)
    try:
        path.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(dir=path, prefix=".write-test.")
        os.close(fd)
        os.unlink(probe)
    except FileExistsError:
        raise UserError(f"{path}: exists and is not a folder; cannot write the {what}") from None
    except OSError as exc:
        raise UserError(f"{path}: cannot write the {what}: {_os_reason(exc)}") from None
    return path


def remove_stale(path: str | Path) -> bool:
    """Remove a file left by an earlier run (so it cannot pass for this run's result).

    Returns:
        True if a file was removed.
    """
    try:
        Path(path).unlink()
    except (FileNotFoundError, NotADirectoryError):  # nothing there
        return False
    return True
