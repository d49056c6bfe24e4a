"""Bench-log format: one CSV row per PWM period, loaded with errors that name column and row.

Format
------
A UTF-8 CSV with a header line (a byte-order mark, as Excel writes it, is accepted). Row k
describes PWM period k, ``[t_k, t_k + T)``:

=====================  ======  ===========================================================
column                 unit    meaning
=====================  ======  ===========================================================
``time_s``             s       t_k, start of the period; strictly increasing, step T = 1/f_PWM
``duty_supply``        --      u_pwm,sup in [0, 1], applied during the period (2.28a)
``duty_exhaust``       --      u_pwm,exh in [0, 1]
``position_m``         m       x_cyl measured at t_k, i.e. *before* this period's duties act
``pressure_pa``        Pa      optional: absolute cylinder pressure at t_k
``current_supply_a``   A       optional: supply coil current at t_k (read, not fitted)
``current_exhaust_a``  A       optional: exhaust coil current at t_k
=====================  ======  ===========================================================

Instead of the fraction columns a log may carry the duty in percent (``duty_supply_pct``,
``duty_exhaust_pct``, 0-100 as the thesis's ``rand`` sequences) or as the period-mean PWM
voltage (``pwm_voltage_supply_v``, ``pwm_voltage_exhaust_v``, 0..V_pwm, converted with the
plant's ``pwm_voltage_v``). Logs sampled faster than the PWM go through :func:`resample`.
"""

from __future__ import annotations

import csv
import io
import math
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pneumo_env.errors import UserError
from pneumo_env.files import atomic_write, read_text

REQUIRED = ("time_s", "position_m")
OPTIONAL = ("pressure_pa", "current_supply_a", "current_exhaust_a")
_SNIFF_BYTES = 65536
DUTY_COLUMNS = {
    "fraction": ("duty_supply", "duty_exhaust"),
    "percent": ("duty_supply_pct", "duty_exhaust_pct"),
    "voltage": ("pwm_voltage_supply_v", "pwm_voltage_exhaust_v"),
}


class LogError(UserError):
    """A bench log that cannot be used; the message names the file, column and row."""


@dataclass(frozen=True)
class BenchLog:
    """A validated bench log, one entry per PWM period (arrays of length n)."""

    time_s: np.ndarray
    duties: np.ndarray
    """(n, 2) float64: supply and exhaust duty in [0, 1] applied in period k."""
    position_m: np.ndarray
    pressure_pa: np.ndarray | None = None
    current_supply_a: np.ndarray | None = None
    current_exhaust_a: np.ndarray | None = None
    source: str = "<memory>"

    def __len__(self) -> int:
        return len(self.time_s)


def _read_csv(path: Path) -> tuple[list[str], np.ndarray]:
    """Header and data of a bench-log CSV.

    The data are parsed by numpy's C reader straight from the file (a 1.5 M-row, 85 MB log
    in about a second, memory ≈ the array); if that fails (an empty field, a quoted value, a
    short line, text, bad UTF-8), the slow row-by-row reader runs to name the column and
    line of the problem.
    """
    try:
        with open(path, "rb") as fh:
            head = fh.read(_SNIFF_BYTES)
    except OSError:
        head = b""  # read_text below names the problem
    if not head or b"\x00" in head:
        return _read_slow(path)
    first = head.split(b"\n", 1)[0].decode("utf-8-sig", errors="replace")
    header = [h.strip() for h in next(csv.reader([first]), [])]
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # "input contained no data": the slow path says so
            data = np.loadtxt(
                path,
                delimiter=",",
                dtype=float,
                ndmin=2,
                skiprows=1,
                comments=None,
                encoding="utf-8-sig",
            )
        if data.shape[1] != len(header) or not any(header):
            raise ValueError("column count")
    except (ValueError, UnicodeDecodeError, UserWarning):
        return _read_slow(path)
    return header, data


def _read_slow(path: Path) -> tuple[list[str], np.ndarray]:
    """The whole file as text, then row by row: every problem named with its line."""
    try:
        text = read_text(path, what="bench-log CSV")
    except UserError as exc:
        raise LogError(str(exc)) from None
    first, _, body = text.partition("\n")
    header = [h.strip() for h in next(csv.reader([first]), [])]
    if not any(header):
        raise LogError(f"{path}: empty file, expected a header line")
    data = _read_rows(path, header, body)
    if data.size == 0:
        raise LogError(f"{path}: no data rows")
    return header, data


def _read_rows(path: Path, header: list[str], body: str) -> np.ndarray:
    """The slow reader: every row checked, empty fields as NaN (reported by :func:`validate`)."""
    rows = []
    for i, row in enumerate(csv.reader(io.StringIO(body)), start=2):
        if not row:
            continue
        if len(row) != len(header):
            raise LogError(f"{path}: line {i} has {len(row)} fields, the header has {len(header)}")
        vals = []
        for name, s in zip(header, row, strict=True):
            try:
                vals.append(float(s) if s.strip() else math.nan)
            except ValueError:
                raise LogError(
                    f"{path}: column {name!r}, line {i}: {s!r} is not a number"
                ) from None
        rows.append(vals)
    return np.array(rows, dtype=float).reshape(len(rows), len(header))


def _check_range(src: str, name: str, v: np.ndarray, lo: float, hi: float) -> None:
    bad = np.flatnonzero(~((v >= lo) & (v <= hi)))
    if bad.size:
        k = int(bad[0])
        raise LogError(
            f"{src}: column {name!r}, row {k} (line {k + 2}): {v[k]!r} is outside the physical "
            f"range [{lo:g}, {hi:g}] ({bad.size} rows out of range)"
        )


def validate(
    log: BenchLog,
    period_s: float,
    stroke_m: float,
    position_tolerance_m: float = 1e-3,
    period_tolerance: float = 0.02,
) -> BenchLog:
    """Check a log against the plant; return it unchanged or raise :class:`LogError`.

    Args:
        log: the log to check.
        period_s: PWM period T [s] of the plant the log is to be compared with.
        stroke_m: piston stroke [m]; positions must lie in [−tol, stroke + tol].
        position_tolerance_m: sensor offset/noise allowance [m] at both stroke ends.
        period_tolerance: allowed deviation of a time step from T, as a fraction of T.

    Raises:
        LogError: naming the column and the first offending row.
    """
    src = log.source
    n = len(log.time_s)
    if n < 2:
        raise LogError(f"{src}: {n} data rows, need at least 2")
    cols = _columns(log)
    for name, v in cols.items():
        if v is None:
            continue
        bad = np.flatnonzero(~np.isfinite(v))
        if bad.size:
            k = int(bad[0])
            raise LogError(
                f"{src}: column {name!r}, row {k} (line {k + 2}) is NaN or empty "
                f"({bad.size} such rows)"
            )
    dt = np.diff(log.time_s)
    bad = np.flatnonzero(dt <= 0.0)
    if bad.size:
        k = int(bad[0]) + 1
        raise LogError(
            f"{src}: column 'time_s' is not strictly increasing at row {k} (line {k + 2}): "
            f"{log.time_s[k - 1]!r} -> {log.time_s[k]!r}"
        )
    bad = np.flatnonzero(np.abs(dt - period_s) > period_tolerance * period_s)
    if bad.size:
        k = int(bad[0]) + 1
        raise LogError(
            f"{src}: column 'time_s', row {k} (line {k + 2}): step {dt[k - 1]:.6g} s is not "
            f"the PWM period {period_s:.6g} s (±{period_tolerance:.0%}); one row per PWM "
            "period is required, use pneumo_env.calibration.logs.resample for faster logs"
        )
    _check_range(src, "duty_supply", cols["duty_supply"], 0.0, 1.0)
    _check_range(src, "duty_exhaust", cols["duty_exhaust"], 0.0, 1.0)
    tol = position_tolerance_m
    _check_range(src, "position_m", log.position_m, -tol, stroke_m + tol)
    if log.pressure_pa is not None:
        _check_range(src, "pressure_pa", log.pressure_pa, 0.0, math.inf)
    return log


def load_log(
    path: str | Path,
    period_s: float,
    stroke_m: float,
    pwm_voltage_v: float = 28.0,
    position_tolerance_m: float = 1e-3,
    period_tolerance: float = 0.02,
) -> BenchLog:
    """Read and validate a bench-log CSV (format in the module docstring).

    Args:
        path: the CSV file.
        period_s: PWM period T [s] of the plant.
        stroke_m: piston stroke [m] (range check of ``position_m``).
        pwm_voltage_v: V_pwm [V], to convert ``pwm_voltage_*_v`` columns into duties.
        position_tolerance_m: allowance [m] beyond the stroke ends.
        period_tolerance: allowed time-step deviation as a fraction of T.

    Raises:
        LogError: missing column, unparsable or NaN value, bad time axis, value out of range.
    """
    path = Path(path)
    header, data = _read_csv(path)
    src = str(path)
    dupes = {h for h in header if header.count(h) > 1}
    if dupes:
        raise LogError(f"{src}: duplicate column(s) {sorted(dupes)}")
    missing = [c for c in REQUIRED if c not in header]
    if missing:
        raise LogError(f"{src}: missing required column {missing[0]!r}; header is {header}")
    kind = next((k for k, cols in DUTY_COLUMNS.items() if all(c in header for c in cols)), None)
    if kind is None:
        raise LogError(
            f"{src}: missing duty columns: need 'duty_supply' and 'duty_exhaust' "
            f"(or {DUTY_COLUMNS['percent']} / {DUTY_COLUMNS['voltage']}); header is {header}"
        )
    scale = {"fraction": 1.0, "percent": 0.01, "voltage": 1.0 / pwm_voltage_v}[kind]

    def col(name: str) -> np.ndarray | None:
        return data[:, header.index(name)].copy() if name in header else None

    duties = np.column_stack([col(c) for c in DUTY_COLUMNS[kind]]) * scale
    log = BenchLog(
        time_s=col("time_s"),
        duties=duties,
        position_m=col("position_m"),
        pressure_pa=col("pressure_pa"),
        current_supply_a=col("current_supply_a"),
        current_exhaust_a=col("current_exhaust_a"),
        source=src,
    )
    return validate(log, period_s, stroke_m, position_tolerance_m, period_tolerance)


def _columns(log: BenchLog) -> dict[str, np.ndarray | None]:
    """The canonical columns of a log, by name (optional ones may be None)."""
    return {
        "time_s": log.time_s,
        "duty_supply": log.duties[:, 0],
        "duty_exhaust": log.duties[:, 1],
        "position_m": log.position_m,
        "pressure_pa": log.pressure_pa,
        "current_supply_a": log.current_supply_a,
        "current_exhaust_a": log.current_exhaust_a,
    }


def write_log(log: BenchLog, path: str | Path) -> None:
    """Write a log in the canonical format (duty fractions; optional columns if present)."""
    cols = {k: v for k, v in _columns(log).items() if v is not None}
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    with atomic_write(path, newline="") as fh:
        w = csv.writer(fh)
        w.writerow(list(cols))
        for row in zip(*cols.values(), strict=True):
            w.writerow([f"{v:.9g}" for v in row])


def resample(
    time_s: np.ndarray,
    duties: np.ndarray,
    position_m: np.ndarray,
    period_s: float,
    pressure_pa: np.ndarray | None = None,
    source: str = "<resampled>",
) -> BenchLog:
    """Turn a log sampled faster than the PWM into one row per period.

    Period k starts at t_k = t_0 + k·T; the position (and pressure) is interpolated
    linearly at t_k, the duties are those in force at t_k (zero-order hold).

    Args:
        time_s: sample times [s], strictly increasing.
        duties: (m, 2) duties in force at each sample.
        position_m: positions [m] at the samples.
        period_s: PWM period T [s].
        pressure_pa: optional pressures [Pa] at the samples.
        source: name used in error messages.
    """
    time_s = np.asarray(time_s, float)
    if np.any(np.diff(time_s) <= 0):
        k = int(np.flatnonzero(np.diff(time_s) <= 0)[0]) + 1
        raise LogError(f"{source}: column 'time_s' is not strictly increasing at row {k}")
    n = int(math.floor((time_s[-1] - time_s[0]) / period_s + 1e-9)) + 1
    grid = time_s[0] + np.arange(n) * period_s
    idx = np.searchsorted(time_s, grid + 1e-6 * period_s, side="right") - 1
    pres = None if pressure_pa is None else np.interp(grid, time_s, pressure_pa)
    return BenchLog(
        time_s=grid,
        duties=np.asarray(duties, float)[idx],
        position_m=np.interp(grid, time_s, position_m),
        pressure_pa=pres,
        source=source,
    )
