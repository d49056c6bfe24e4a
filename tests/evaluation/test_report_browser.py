"""The HTML report opens in a real browser (headless Chromium) without errors, every chart shown.

Needs Debian's ``chromium``; ``.ci/run`` installs it and sets ``PNEUMO_REQUIRE_CHROMIUM=1``,
so in CI a missing browser fails the test instead of skipping it.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess

import pytest

from pneumo_env.evaluation.scoreboard import write_report
from pneumo_env.evaluation.suite import run_jobs, suite_jobs

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = (
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--enable-logging=stderr", "--v=0", "--virtual-time-budget=5000",
)  # fmt: skip


def test_report_loads_in_headless_chromium(tmp_path) -> None:
    if CHROMIUM is None:
        if os.environ.get("PNEUMO_REQUIRE_CHROMIUM") == "1":
            pytest.fail("chromium is required here (PNEUMO_REQUIRE_CHROMIUM=1) but not found")
        pytest.skip("chromium not installed (apt-get install -y chromium)")
    jobs = suite_jobs(["pid", "fuzzy_i"], ["sine", "step_ladder", "end_stop_holds"], ["nominal"],
                      seeds=[1000, 1001], steps=100)  # fmt: skip
    paths = write_report(run_jobs(jobs), tmp_path / "report", candidates=["fuzzy_i"],
                         baselines=["pid"])  # fmt: skip
    url = paths["html"].resolve().as_uri()
    profile = tmp_path / "profile"
    dom = subprocess.run(
        [CHROMIUM, *FLAGS, f"--user-data-dir={profile}", "--dump-dom", url],
        capture_output=True, text=True, timeout=120, check=True,
    )  # fmt: skip
    assert 'data-charts-ok="3"' in dom.stdout and 'data-charts="3"' in dom.stdout, dom.stdout[:500]
    assert "report loaded: 3/3 charts" in dom.stdout
    console = [line for line in dom.stderr.splitlines() if "CONSOLE" in line]
    assert not [c for c in console if re.search(r"Uncaught|Error|Failed", c)], console
    shot = tmp_path / "shot.png"
    subprocess.run(
        [CHROMIUM, *FLAGS, f"--user-data-dir={profile}", f"--screenshot={shot}",
         "--window-size=1400,2400", url],
        capture_output=True, text=True, timeout=120, check=True,
    )  # fmt: skip
    assert shot.stat().st_size > 20_000  # a rendered page with charts, not a blank one
