"""Matplotlib plots of an episode log for :meth:`PneumoActuatorEnv.render`.

matplotlib is imported inside the functions only, so importing the env never loads it.
A log is an ``(n, 6)`` array of rows ``[t, reference, position, supply duty, exhaust duty,
pressure in bar]`` (:data:`LOG_COLUMNS`).
"""

from __future__ import annotations

from typing import Any

import numpy as np

LOG_COLUMNS = ("time_s", "reference", "position", "supply_duty", "exhaust_duty", "pressure_bar")


def plot_log(fig: Any, log: np.ndarray) -> None:
    """Plot reference and position, both duties and the pressure into ``fig``."""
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


def draw_rgb(log: np.ndarray) -> np.ndarray:
    """Off-screen figure as an ``(H, W, 3)`` uint8 array (no pyplot, no window)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 4.8), dpi=80)
    canvas = FigureCanvasAgg(fig)
    plot_log(fig, log)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())[..., :3].copy()


def draw_human(log: np.ndarray, fig: Any) -> Any:
    """Redraw into the interactive pyplot figure ``fig`` (opened if None or closed)."""
    import matplotlib.pyplot as plt

    if fig is None or not plt.fignum_exists(fig.number):
        fig = plt.figure(figsize=(6.4, 4.8), dpi=80)
    fig.clear()
    plot_log(fig, log)
    plt.pause(0.001)
    return fig


def close_figure(fig: Any) -> None:
    """Close a pyplot figure opened by :func:`draw_human`."""
    import matplotlib.pyplot as plt

    plt.close(fig)
