"""Reference profiles read from CSV files, with errors that name the file, the row and the column.

A profile file is UTF-8 text (a leading byte-order mark is accepted) with a header row and
comma-separated numbers::

    time_s,reference
    0.0,0.0
    0.1,0.05

``time_s`` [s] must increase strictly from row to row; the reference column (default
``reference``) [fraction of stroke] must lie in [0, 1]. Other columns are ignored; blank lines
and lines starting with ``#`` are skipped. Rows are numbered as in a text editor (the header is
row 1 unless comment lines precede it).

:class:`CsvProfile` replays a file as a reference generator, linearly interpolated to the
PWM grid. An episode that runs past the file's last time is an error unless ``hold_last=True``
is given (then the last value is held).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from pneumo_env.files import read_text

TIME_COLUMN = "time_s"
_TIME_TOLERANCE_S = 1e-9
"""Slack on the file's last time when checking that it covers the episode [s]."""


def _read_text(path: Path) -> str:
    """The file's text (:func:`pneumo_env.files.read_text`: binary and non-UTF-8 content and
    unreadable files raise a ``UserError`` naming the file; a leading BOM is dropped)."""
    return read_text(path, "reference profile (CSV)")


def _number(path: Path, row: int, column: str, cell: str) -> float:
    try:
        value = float(cell)
    except ValueError:
        raise ValueError(
            f"profile {path}, row {row}, column {column!r}: {cell.strip()!r} is not a number"
        ) from None
    if not math.isfinite(value):
        raise ValueError(f"profile {path}, row {row}, column {column!r}: {value!r} is not finite")
    return value


def load_profile(path: str | Path, column: str = "reference") -> tuple[np.ndarray, np.ndarray]:
    """Read a CSV profile: its ``time_s`` column and a reference column.

    Args:
        path: the CSV file (format: see the module docstring).
        column: name of the reference column [fraction of stroke].

    Returns:
        ``(time_s, reference)``, float64 arrays of equal length >= 1.

    Raises:
        ValueError: unreadable or binary file, no header, missing column (the message lists
            the columns present), a missing or non-numeric cell, a time that does not increase,
            or a reference outside [0, 1]; the message names the file, the row and the column.
    """
    path = Path(path)
    lines = _read_text(path).splitlines()
    rows = [(i + 1, line) for i, line in enumerate(lines)]
    rows = [(n, line) for n, line in rows if line.strip() and not line.lstrip().startswith("#")]
    if not rows:
        raise ValueError(f"profile {path}: empty (no header row)")
    parsed = list(csv.reader([line for _, line in rows]))
    header = [name.strip() for name in parsed[0]]
    for name in (TIME_COLUMN, column):
        if name not in header:
            raise ValueError(
                f"profile {path}, row {rows[0][0]}: no column {name!r}; columns: {header}"
            )
    it, ir = header.index(TIME_COLUMN), header.index(column)
    if len(rows) < 2:
        raise ValueError(f"profile {path}: no data rows after the header")
    times: list[float] = []
    values: list[float] = []
    for (row, _), cells in zip(rows[1:], parsed[1:], strict=True):
        for index, name in ((it, TIME_COLUMN), (ir, column)):
            if index >= len(cells) or not cells[index].strip():
                raise ValueError(f"profile {path}, row {row}, column {name!r}: missing value")
        t = _number(path, row, TIME_COLUMN, cells[it])
        r = _number(path, row, column, cells[ir])
        if times and not t > times[-1]:
            raise ValueError(
                f"profile {path}, row {row}, column {TIME_COLUMN!r}: {t!r} s does not "
                f"increase on the previous row's {times[-1]!r} s (time must increase strictly)"
            )
        if not 0.0 <= r <= 1.0:
            raise ValueError(
                f"profile {path}, row {row}, column {column!r}: {r!r} is outside [0, 1] "
                "(fraction of stroke)"
            )
        times.append(t)
        values.append(r)
    return np.array(times), np.array(values)


@dataclass(frozen=True, slots=True)
class CsvProfile:
    """A reference replayed from a CSV file from its first time, linearly interpolated.

    An episode longer than the file raises :class:`ValueError` unless ``hold_last`` is set.
    """

    path: str
    """CSV file with columns ``time_s`` [s] and ``column`` (see the module docstring)."""
    column: str = "reference"
    """Name of the reference column [fraction of stroke]."""
    hold_last: bool = False
    """Hold the last value when the episode runs past the file's last time (else an error)."""
    _data: tuple[np.ndarray, np.ndarray] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_data", load_profile(self.path, self.column))

    @property
    def duration_s(self) -> float:
        """Time span covered by the file, last minus first time [s]."""
        t = self._data[0]
        return float(t[-1] - t[0])

    def generate(self, rng: np.random.Generator, n_steps: int, dt: float) -> np.ndarray:
        """``n_steps`` samples at ``t0 + k·dt`` (``rng`` is not used).

        Raises:
            ValueError: the episode needs times past the file's end and ``hold_last`` is False.
        """
        t, r = self._data
        times = t[0] + np.arange(n_steps) * dt
        if n_steps > 0 and times[-1] > t[-1] + _TIME_TOLERANCE_S and not self.hold_last:
            raise ValueError(
                f"profile {self.path}: covers {self.duration_s:g} s but the episode needs "
                f"{(n_steps - 1) * dt:g} s ({n_steps} samples at {dt:g} s); pass hold_last=True "
                "to hold the last value"
            )
        return np.interp(times, t, r)
