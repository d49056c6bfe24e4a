"""Progress lines of a long calibration: what it will cost, and how far it is."""

from __future__ import annotations

import time
from collections.abc import Callable

PROGRESS_INTERVAL_S = 10.0
"""Least wall time [s] between two progress lines within one pass of a fit."""


class Progress:
    """Counts simulations and passes lines to ``report``: the lines :func:`.fit.calibrate`
    says, plus one every :data:`PROGRESS_INTERVAL_S` of wall time between them."""

    def __init__(self, report: Callable[[str], None] | None) -> None:
        self.report = report
        self.t0 = self.last = time.perf_counter()
        self.simulations = 0

    def simulated(self) -> None:
        self.simulations += 1
        now = time.perf_counter()
        if self.report is not None and now - self.last >= PROGRESS_INTERVAL_S:
            self.last = now
            self.report(f"  ... {self.simulations} simulations, {now - self.t0:.0f} s elapsed")

    def say(self, text: str) -> None:
        if self.report is not None:
            self.last = time.perf_counter()
            self.report(text)


def duration_text(seconds: float) -> str:
    """``seconds`` as "42 s", "17 min" or "3.5 h"."""
    if seconds < 120:
        return f"{seconds:.0f} s"
    return f"{seconds / 60:.0f} min" if seconds < 7200 else f"{seconds / 3600:.1f} h"
