"""PNG figures: the cycle with zooms (Figures 6.12-6.15), openings, steps, robustness."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from pneumo_env.evaluation.runner import Trajectory
from pneumo_env.files import savefig


def _figure(width: float, height: float) -> Any:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), dpi=100)
    FigureCanvasAgg(fig)
    return fig


def zoom_windows(
    time_s: np.ndarray, reference: np.ndarray, width_s: float = 8.0
) -> dict[str, tuple[float, float]]:
    """Windows around the fastest rise, the fastest fall and the most alternating stretch."""
    t, r = np.asarray(time_s), np.asarray(reference)
    dt = float(t[1] - t[0])
    w = max(2, round(width_s / dt))
    lag = max(1, round(0.5 / dt))
    change = np.zeros_like(r)
    change[lag:] = r[lag:] - r[:-lag]
    half = width_s / 2

    def around(k: int) -> tuple[float, float]:
        c = float(np.clip(t[k], t[0] + half, t[-1] - half))
        return (c - half, c + half)

    sign = np.sign(np.diff(r))
    flips = np.abs(np.diff(sign[sign != 0])) > 0 if np.any(sign) else np.zeros(0, bool)
    idx = np.nonzero(sign)[0][1:][flips] if flips.size else np.zeros(0, int)
    counts = np.zeros(len(r))
    counts[idx] = 1
    density = np.convolve(counts, np.ones(w), mode="same")
    return {
        "rapid increase": around(int(np.argmax(change))),
        "rapid decrease": around(int(np.argmin(change))),
        "alternating": around(int(np.argmax(density))),
    }


def plot_cycle(trajectories: dict[str, Trajectory], path: str | Path, title: str = "") -> None:
    """Reference and every policy's position over the cycle, plus three zooms."""
    fig = _figure(12, 8)
    gs = fig.add_gridspec(2, 3, height_ratios=(1.2, 1))
    first = next(iter(trajectories.values()))
    windows = zoom_windows(first.time_s, first.reference)
    ax = fig.add_subplot(gs[0, :])
    axes = [ax] + [fig.add_subplot(gs[1, j]) for j in range(3)]
    for a, (label, win) in zip(axes, [("full cycle", None), *windows.items()], strict=True):
        sl = slice(None) if win is None else slice(*np.searchsorted(first.time_s, win))
        a.plot(first.time_s[sl], first.reference[sl], "k--", lw=1.2, label="reference")
        for name, tr in trajectories.items():
            a.plot(tr.time_s[sl], tr.position[sl], lw=0.8, label=name)
        a.set_title(label, fontsize=9)
        a.set_xlabel("time [s]")
        a.set_ylabel("position [stroke]")
        if win is not None:
            ax.axvspan(*win, color="0.85", zorder=0)
    ax.legend(loc="upper right", fontsize=7, ncol=4)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    savefig(fig, path)


def plot_openings(rows: list[dict[str, Any]], path: str | Path) -> None:
    """Bar chart of supply and exhaust openings per policy (Table 6.3)."""
    fig = _figure(7, 4)
    ax = fig.add_subplot()
    names = [r["policy"] for r in rows]
    x = np.arange(len(names))
    ax.bar(x - 0.2, [r["openings_supply"] for r in rows], 0.4, label="supply")
    ax.bar(x + 0.2, [r["openings_exhaust"] for r in rows], 0.4, label="exhaust")
    ax.set_xticks(x, names, rotation=20, fontsize=8)
    ax.set_ylabel("valve openings")
    ax.legend()
    fig.tight_layout()
    savefig(fig, path)


def plot_steps(trajectories: dict[str, list[Trajectory]], path: str | Path) -> None:
    """All step tests, one panel each, every policy overlaid."""
    first = next(iter(trajectories.values()))
    n = len(first)
    cols = min(n, 3)
    rows = -(-n // cols)
    fig = _figure(4 * cols, 2.6 * rows)
    for j in range(n):
        ax = fig.add_subplot(rows, cols, j + 1)
        ax.plot(first[j].time_s, first[j].reference, "k--", lw=1)
        for name, trs in trajectories.items():
            ax.plot(trs[j].time_s, trs[j].position, lw=0.9, label=name)
        ax.set_xlabel("time [s]", fontsize=8)
        if j == 0:
            ax.legend(fontsize=6)
    fig.tight_layout()
    savefig(fig, path)


def plot_robustness(rows: list[dict[str, Any]], path: str | Path) -> None:
    """Error and openings against coil temperature, off phase and valve spread."""
    factors = list(dict.fromkeys(r["factor"] for r in rows))
    policies = list(dict.fromkeys(r["policy"] for r in rows))
    fig = _figure(4 * len(factors), 6)
    for j, factor in enumerate(factors):
        sub = [r for r in rows if r["factor"] == factor]
        labels = list(dict.fromkeys(r["variant"] for r in sub))
        x = np.arange(len(labels))
        for i, key in enumerate(("mean_rel_error_pct", "openings_total")):
            ax = fig.add_subplot(2, len(factors), i * len(factors) + j + 1)
            for p in policies:
                vals = [next(r[key] for r in sub if r["policy"] == p and r["variant"] == lab)
                        for lab in labels]  # fmt: skip
                ax.plot(x, vals, "o-", label=p)
            ax.set_xticks(x, labels, rotation=20, fontsize=7)
            ax.set_title(factor if i == 0 else "", fontsize=9)
            ax.set_ylabel("mean rel. error [%]" if key.startswith("mean") else "openings")
            if i == 0 and j == 0:
                ax.legend(fontsize=6)
    fig.tight_layout()
    savefig(fig, path)
