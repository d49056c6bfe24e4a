"""Run-time data is package data: the tuned controller configs travel with ``baselines``.

A wheel holds the packages and their declared package data, nothing else of the checkout.
These tests copy a package alone into a temporary folder (as a wheel would put it into
site-packages) and check that it behaves exactly as in the checkout.
"""

from __future__ import annotations

import dataclasses
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

import baselines
from baselines import CONTROLLERS, make_config, tuned_config_file, tuned_dir
from baselines.base import config_from_dict

ROOT = Path(__file__).resolve().parents[2]
TUNED = sorted(n for n, c in CONTROLLERS.items() if c.tuned is not None)


def test_the_tuned_configs_live_in_the_baselines_package():
    """One source of truth: ``baselines/configs/``; the old top-level folder is gone."""
    assert Path(str(tuned_dir())) == ROOT / "baselines" / "configs"
    assert not (ROOT / "configs" / "baselines").exists()
    files = {p.name for p in (ROOT / "baselines" / "configs").glob("*.yaml")}
    # every file is a controller's tuned config or the identification record they share
    assert files == {CONTROLLERS[n].tuned for n in TUNED} | {"feedforward_nominal.yaml"}


@pytest.mark.parametrize("name", TUNED)
def test_make_config_reads_the_tuned_file(name):
    data = yaml.safe_load(tuned_config_file(name).read_text())
    data.pop("tuning", None)
    data.pop("plant_version", None)
    tuned = config_from_dict(CONTROLLERS[name].config, data)
    assert make_config(name) == tuned
    assert tuned != CONTROLLERS[name].config()  # tuning changed something


def test_a_controller_without_a_tuned_file_says_so_in_the_registry():
    assert CONTROLLERS["oracle"].tuned is None and tuned_config_file("oracle") is None
    assert make_config("oracle") == CONTROLLERS["oracle"].config()


def test_a_missing_tuned_file_is_an_error_not_the_defaults(monkeypatch):
    entry = CONTROLLERS["pid"]
    monkeypatch.setitem(CONTROLLERS, "pid", entry._replace(tuned="no_such_file.yaml"))
    with pytest.raises(FileNotFoundError, match=r"tuned config of 'pid'.*no_such_file\.yaml"):
        make_config("pid")


_PROBE = """
import dataclasses, json, sys
import baselines
assert baselines.__file__.startswith(sys.argv[1]), baselines.__file__
print(json.dumps({n: dataclasses.asdict(baselines.make_config(n))
                  for n in baselines.CONTROLLERS}))
"""


def test_the_baselines_package_alone_gives_the_tuned_controllers(tmp_path):
    """``baselines`` copied without the rest of the checkout (and run from elsewhere) gives
    the same configs: nothing is found relative to the source tree or the cwd."""
    site = tmp_path / "site"
    shutil.copytree(
        Path(baselines.__file__).parent, site / "baselines", ignore=shutil.ignore_patterns("*.pyc")
    )
    pneumo = Path(sys.modules["pneumo_env"].__file__).parent
    shutil.copytree(pneumo, site / "pneumo_env", ignore=shutil.ignore_patterns("__pycache__"))
    run_dir = tmp_path / "elsewhere"
    run_dir.mkdir()
    out = subprocess.run(
        [sys.executable, "-c", _PROBE, str(site)],
        cwd=run_dir,
        env={"PYTHONPATH": str(site), "PATH": "/usr/bin:/bin", "NUMBA_CACHE_DIR": str(tmp_path)},
        capture_output=True,
        text=True,
        timeout=300,
        check=True,
    )
    here = {n: dataclasses.asdict(make_config(n)) for n in CONTROLLERS}
    assert json.loads(out.stdout) == json.loads(json.dumps(here))
