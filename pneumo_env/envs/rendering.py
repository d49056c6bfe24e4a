"""Frames of an episode log for :meth:`PneumoActuatorEnv.render`: fast, matplotlib-labelled.

A log is an ``(n, 6)`` array of rows ``[t, reference, position, supply duty, exhaust duty,
pressure in bar]`` (:data:`LOG_COLUMNS`). A frame (:data:`FRAME_SHAPE`, 512 × 384 RGB) has
three panels over the episode so far: reference (black, dashed) and position (blue) in
fractions of the stroke; supply duty (green) and minus the exhaust duty (red) as steps; the
cylinder pressure in bar (magenta).

Speed. A full matplotlib redraw per frame costs 0.2-0.3 s, so recording a 500-step episode
with ``RecordVideo`` took minutes. Here matplotlib draws only the *background* (axes, ticks,
labels, legends) once per axis range and :func:`draw_rgb` rasterises the curves into a copy
of it with numpy: per pixel column the span of the curve, so the cost grows with the frame
size and linearly in the log length, not with a figure redraw (``benchmarks/bench_render.py``:
thousands of frames/s for a 500-step episode). The time axis runs from 0 to a "nice" value
at or above the last time (1, 1.5, 2, 3, 4, 5, 6, 8 × 10^k s), the pressure axis from 0 to
one at or above the highest pressure, so a background is redrawn only when a curve outgrows
its axis (about ten times in a 500-step episode).

``human`` mode shows the same frame in a pyplot window (headless backends: no window, no
error). matplotlib is imported inside the functions only, so importing the env never loads it.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from dataclasses import dataclass
from typing import Any

import numpy as np

LOG_COLUMNS = ("time_s", "reference", "position", "supply_duty", "exhaust_duty", "pressure_bar")
FRAME_SHAPE = (384, 512, 3)
"""(height, width, RGB) of a frame: a 6.4 × 4.8 inch figure at 80 dpi (as before)."""
_DPI = 80
_NICE = (1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0)
_STROKE_LIMITS = (-0.05, 1.05)
_DUTY_LIMITS = (-1.05, 1.05)
_CACHE_SIZE = 16
"""Backgrounds kept (0.6 MB each): all the axis ranges of a few episodes."""
_DASH_PX = 6
_NON_INTERACTIVE = {"agg", "pdf", "ps", "svg", "pgf", "cairo", "template"}


def nice_ceiling(value: float, minimum: float = 1.0) -> float:
    """The smallest of 1, 1.5, 2, 3, 4, 5, 6, 8 × 10^k that is >= ``value`` (>= ``minimum``)."""
    v = max(float(value), minimum) if math.isfinite(value) else minimum
    k = math.floor(math.log10(v))
    for m in _NICE:
        top = m * 10.0**k
        if top >= v * (1.0 - 1e-12):
            return top
    return 10.0 ** (k + 1)  # pragma: no cover - _NICE ends at 10


@dataclass(frozen=True)
class _Panel:
    """Pixel geometry of one axes: data (t, v) -> (column, row) of the frame."""

    col0: float
    col_per_s: float
    row0: float
    row_per_unit: float
    v0: float
    left: int
    right: int
    top: int
    bottom: int


@dataclass(frozen=True)
class _Background:
    image: np.ndarray
    panels: tuple[_Panel, _Panel, _Panel]
    legends: tuple[tuple[int, int, int, int], ...]
    """(top, bottom, left, right) pixel boxes of the legends, pasted back over the curves."""
    colors: dict[str, np.ndarray]


_backgrounds: OrderedDict[tuple[float, float], _Background] = OrderedDict()
_FIGURE: Any = None


def plot_log(fig: Any, log: np.ndarray) -> None:
    """Plot reference and position, both duties and the pressure into ``fig`` (matplotlib)."""
    t = log[:, 0]
    ax1, ax2, ax3 = fig.subplots(3, 1, sharex=True)
    ax1.plot(t, log[:, 1], "k--", label="reference")
    ax1.plot(t, log[:, 2], "b", label="position")
    ax1.set_ylabel("stroke [-]")
    ax1.legend(loc="upper right", fontsize=7)
    ax2.step(t, log[:, 3], "g", where="post", label="supply duty")
    ax2.step(t, -log[:, 4], "r", where="post", label="−exhaust duty")
    ax2.set_ylabel("duty [-]")
    ax2.legend(loc="upper right", fontsize=7)
    ax3.plot(t, log[:, 5], "m")
    ax3.set_ylabel("pressure [bar]")
    ax3.set_xlabel("time [s]")


def _figure() -> tuple[Any, Any, tuple[Any, Any, Any], tuple[Any, Any]]:
    """The one off-screen figure the backgrounds are drawn in (created on first use; only
    its axis limits change afterwards, which redraws in about a third of the time)."""
    global _FIGURE
    if _FIGURE is None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        h, w, _ = FRAME_SHAPE
        fig = Figure(figsize=(w / _DPI, h / _DPI), dpi=_DPI)
        canvas = FigureCanvasAgg(fig)
        ax1, ax2, ax3 = fig.subplots(3, 1, sharex=True)
        ax1.plot([], [], "k--", label="reference")
        ax1.plot([], [], "b", label="position")
        ax1.set_ylabel("stroke [-]")
        ax1.set_ylim(*_STROKE_LIMITS)
        ax2.plot([], [], "g", label="supply duty")
        ax2.plot([], [], "r", label="−exhaust duty")
        ax2.set_ylabel("duty [-]")
        ax2.set_ylim(*_DUTY_LIMITS)
        ax3.set_ylabel("pressure [bar]")
        ax3.set_xlabel("time [s]")
        legends = (
            ax1.legend(loc="upper right", fontsize=7),
            ax2.legend(loc="upper right", fontsize=7),
        )
        for ax in (ax1, ax2, ax3):
            ax.grid(alpha=0.25)
        fig.align_ylabels()
        _FIGURE = (fig, canvas, (ax1, ax2, ax3), legends)
    return _FIGURE


def _background(t_max: float, p_max: float) -> _Background:
    """The labelled, empty axes for time range [0, t_max] and pressure range [0, p_max]."""
    key = (t_max, p_max)
    if key in _backgrounds:
        _backgrounds.move_to_end(key)
        return _backgrounds[key]
    from matplotlib.colors import to_rgb

    h, w, _ = FRAME_SHAPE
    _, canvas, (ax1, ax2, ax3), legends = _figure()
    ax3.set_ylim(0.0, p_max)
    ax3.set_xlim(0.0, t_max)
    canvas.draw()
    image = np.asarray(canvas.buffer_rgba())[..., :3].copy()

    def box(bbox: Any) -> tuple[int, int, int, int]:
        return (
            max(int(math.floor(h - bbox.y1)), 0),
            min(int(math.ceil(h - bbox.y0)), h),
            max(int(math.floor(bbox.x0)), 0),
            min(int(math.ceil(bbox.x1)), w),
        )

    panels = []
    for ax in (ax1, ax2, ax3):
        (c0, r0), (c1, r1) = ax.transData.transform(
            [(0.0, ax.get_ylim()[0]), (t_max, ax.get_ylim()[1])]
        )
        top, bottom, left, right = box(ax.get_window_extent())
        panels.append(
            _Panel(
                col0=c0,
                col_per_s=(c1 - c0) / t_max,
                row0=h - r0,
                row_per_unit=(r1 - r0) / (ax.get_ylim()[1] - ax.get_ylim()[0]),
                v0=ax.get_ylim()[0],
                left=left + 1,
                right=right - 1,
                top=top + 1,
                bottom=bottom - 1,
            )
        )
    colors = {c: (np.array(to_rgb(c)) * 255).round().astype(np.uint8) for c in "kbgrm"}
    bg = _Background(
        image,
        tuple(panels),
        tuple(box(lg.get_window_extent(canvas.get_renderer())) for lg in legends),
        colors,
    )
    _backgrounds[key] = bg
    while len(_backgrounds) > _CACHE_SIZE:
        _backgrounds.popitem(last=False)
    return bg


def _draw_curve(
    img: np.ndarray,
    panel: _Panel,
    t: np.ndarray,
    v: np.ndarray,
    color: np.ndarray,
    step: bool = False,
    dashed: bool = False,
) -> None:
    """Rasterise the curve (t, v) into ``img`` inside ``panel``, about 2 px wide.

    Per pixel column the curve covers the rows between the lowest and highest of: the
    samples in that column and the curve's value at this and the previous column's centre
    (linear interpolation, or the held value for a ``step`` plot), so steep segments stay
    connected and the cost is O(n + width · height) per curve.
    """
    ok = np.isfinite(t) & np.isfinite(v)
    t, v = t[ok], v[ok]
    if t.size == 0:
        return
    cols = np.floor(panel.col0 + t * panel.col_per_s).astype(np.int64)
    c_first = max(int(cols[0]), panel.left)
    c_last = min(int(cols[-1]), panel.right - 1)
    if c_last < c_first:
        return
    centres = np.arange(c_first - 1, c_last + 1) + 0.5
    tc = (centres - panel.col0) / panel.col_per_s
    if step:
        at = v[np.clip(np.searchsorted(t, tc, side="right") - 1, 0, t.size - 1)]
    else:
        at = np.interp(tc, t, v)
    lo = np.minimum(at[1:], at[:-1])
    hi = np.maximum(at[1:], at[:-1])
    inside = (cols >= c_first) & (cols <= c_last)
    if inside.any():  # samples within a column (many samples per column on long logs)
        ci, vi = cols[inside] - c_first, v[inside]
        starts = np.flatnonzero(np.r_[True, np.diff(ci) != 0])
        where = ci[starts]
        lo[where] = np.minimum(lo[where], np.minimum.reduceat(vi, starts))
        hi[where] = np.maximum(hi[where], np.maximum.reduceat(vi, starts))
    # value -> row (rows grow downwards); half a pixel either side: a 2 px line
    r_lo = np.floor(panel.row0 - (hi - panel.v0) * panel.row_per_unit - 0.5)
    r_hi = np.floor(panel.row0 - (lo - panel.v0) * panel.row_per_unit + 0.5)
    r_lo = np.clip(r_lo, panel.top, panel.bottom).astype(np.int64)
    r_hi = np.clip(r_hi, panel.top - 1, panel.bottom - 1).astype(np.int64)
    rows = np.arange(panel.top, panel.bottom)[:, None]
    mask = (rows >= r_lo[None, :]) & (rows <= r_hi[None, :])
    if dashed:  # gaps in flat stretches only: a jump is drawn whole
        gap = ((np.arange(c_first, c_last + 1) // _DASH_PX) % 2) == 1
        mask[:, gap & (r_hi - r_lo <= 2)] = False
    mask[:, 1:] |= mask[:, :-1]  # 2 px wide where the curve is steep
    region = img[panel.top : panel.bottom, c_first : c_last + 1]
    region[mask] = color


def draw_rgb(log: np.ndarray) -> np.ndarray:
    """The frame of ``log`` as a :data:`FRAME_SHAPE` uint8 array (no pyplot, no window)."""
    log = np.asarray(log, dtype=np.float64).reshape(-1, len(LOG_COLUMNS))
    t = log[:, 0]
    t_end = float(np.nanmax(t)) if t.size else 0.0
    p = log[:, 5]
    p_top = float(np.nanmax(p[np.isfinite(p)])) if np.isfinite(p).any() else 0.0
    bg = _background(nice_ceiling(t_end), nice_ceiling(p_top))
    img = bg.image.copy()
    if t.size:
        stroke, duty, pressure = bg.panels
        _draw_curve(img, stroke, t, log[:, 1], bg.colors["k"], dashed=True)
        _draw_curve(img, stroke, t, log[:, 2], bg.colors["b"])
        _draw_curve(img, duty, t, log[:, 3], bg.colors["g"], step=True)
        _draw_curve(img, duty, t, -log[:, 4], bg.colors["r"], step=True)
        _draw_curve(img, pressure, t, p, bg.colors["m"])
        for top, bottom, left, right in bg.legends:  # legends stay readable over the curves
            img[top:bottom, left:right] = bg.image[top:bottom, left:right]
    return img


def _interactive_backend() -> bool:
    import matplotlib

    backend = str(matplotlib.get_backend()).lower()
    return backend not in _NON_INTERACTIVE and not backend.startswith("module://")


def draw_human(log: np.ndarray, fig: Any) -> Any:
    """Show the frame of ``log`` in the pyplot figure ``fig`` (opened if None or closed).

    On a non-interactive backend (Agg, headless) the figure is updated but no event loop
    runs, so it costs little and never warns.
    """
    import matplotlib.pyplot as plt

    frame = draw_rgb(log)
    if fig is None or not plt.fignum_exists(fig.number):
        h, w, _ = FRAME_SHAPE
        fig = plt.figure(figsize=(w / _DPI, h / _DPI), dpi=_DPI)
        ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
        ax.set_axis_off()
        ax.imshow(frame, interpolation="nearest")
    else:
        fig.axes[0].images[0].set_data(frame)
    if _interactive_backend():
        fig.canvas.draw_idle()
        plt.pause(0.001)
    return fig


def close_figure(fig: Any) -> None:
    """Close a pyplot figure opened by :func:`draw_human`."""
    import matplotlib.pyplot as plt

    plt.close(fig)
