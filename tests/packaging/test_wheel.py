"""Installed like a product: the wheel holds every run-time file and behaves like the checkout.

Builds the wheel from a copy of the packages (so no ``build/`` is left in the checkout),
checks its data files byte for byte, installs it with its ``rl`` extra into a fresh venv
(torch pinned first, as the Makefile does) and, from a folder outside the repository, runs
``pneumo-env demo --quick``, the shipped agents' golden records and the controllers'
configs, comparing each with the checkout. One module-scoped build and install (a few
minutes the first time, pip's cache makes later installs faster).
"""

from __future__ import annotations

import csv
import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = ("pneumo_env", "baselines", "agents")
DATA = ("pneumo_env/data", "baselines/configs", "agents/shipped")
"""Folders of run-time data files (everything in them must be in the wheel)."""
TORCH = "torch==2.13.0"
"""The CPU build on the machine (pyproject's ``rl`` extra pins the same)."""


def _clean_env(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    return {**env, **extra}


def _run(cmd: list[str], cwd: Path, env: dict[str, str], timeout: float = 900) -> str:
    out = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert out.returncode == 0, f"{cmd} failed:\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}"
    return out.stdout


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> dict[str, Path]:
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"
    src.mkdir()
    for f in ("pyproject.toml", "README.md"):
        shutil.copyfile(ROOT / f, src / f)
    junk = shutil.ignore_patterns("__pycache__", "*.pyc", "*.nbi", "*.nbc", ".*")
    for pkg in PACKAGES:
        shutil.copytree(ROOT / pkg, src / pkg, ignore=junk)
    env = _clean_env()
    _run(
        [sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", str(src), "-w", str(tmp)],
        tmp,
        env,
    )
    (wheel,) = tmp.glob("pneumo_env-*.whl")
    venv = tmp / "venv"
    _run([sys.executable, "-m", "venv", str(venv)], tmp, env)
    python = venv / "bin" / "python"
    _run([str(python), "-m", "pip", "install", "-q", TORCH], tmp, env)
    _run([str(python), "-m", "pip", "install", "-q", f"{wheel}[rl]"], tmp, env)
    outside = tmp / "outside"
    outside.mkdir()
    return {"wheel": wheel, "venv": venv, "python": python, "outside": outside, "tmp": tmp}


def _data_files() -> list[str]:
    files = []
    for d in DATA:
        files += [
            str(p.relative_to(ROOT))
            for p in sorted((ROOT / d).rglob("*"))
            if p.is_file() and "__pycache__" not in p.parts and not p.name.startswith(".")
        ]
    return files


def test_the_wheel_holds_every_run_time_file_byte_for_byte(built):
    data = _data_files()
    assert {"baselines/configs/pid.yaml", "agents/shipped/v1_sac_scratch/model.zip"} <= set(data)
    with zipfile.ZipFile(built["wheel"]) as zf:
        names = set(zf.namelist())
        for f in data:
            assert f in names, f"{f} is not in the wheel"
            assert zf.read(f) == (ROOT / f).read_bytes(), f"{f} differs in the wheel"
        modules = {
            str(p.relative_to(ROOT))
            for pkg in PACKAGES
            for p in (ROOT / pkg).rglob("*.py")
            if "__pycache__" not in p.parts
        }
        assert modules <= names, sorted(modules - names)
        assert not [n for n in names if n.startswith(("tests/", "runs/", "configs/"))]


def test_the_install_is_used_not_the_checkout(built):
    probe = "import agents, baselines, pneumo_env; print(pneumo_env.__file__, agents.__file__)"
    out = _run([str(built["python"]), "-c", probe], built["outside"], _clean_env())
    for path in out.split():
        assert Path(path).is_relative_to(built["venv"]) and not Path(path).is_relative_to(ROOT)


_CONFIGS = """
import dataclasses, json, baselines
print(json.dumps({n: dataclasses.asdict(baselines.make_config(n)) for n in baselines.CONTROLLERS}))
"""


def test_the_installed_controllers_are_the_tuned_ones(built):
    installed = _run([str(built["python"]), "-c", _CONFIGS], built["outside"], _clean_env())
    here = _run([sys.executable, "-c", _CONFIGS], built["outside"], _checkout_env())
    assert json.loads(installed) == json.loads(here)


def test_the_installed_shipped_agents_reproduce_their_golden_records(built):
    probe = (
        "from agents import catalog, shipping\n"
        "names = catalog.shipped_names()\n"
        "for n in names: shipping.verify(n)\n"
        "print(' '.join(names))"
    )
    out = _run([str(built["python"]), "-c", probe], built["outside"], _clean_env())
    expected = sorted(p.name for p in (ROOT / "agents/shipped").iterdir() if p.is_dir())
    assert out.split() == expected


def _checkout_env() -> dict[str, str]:
    return _clean_env(PYTHONPATH=str(ROOT))


def _rows(path: Path) -> list[dict[str, str]]:
    rows = list(csv.DictReader(path.open()))
    for r in rows:
        r.pop("cpu_s_per_seed")  # timing, the only column that may differ
    return rows


def test_the_installed_demo_quick_equals_the_checkouts(built):
    """``pneumo-env demo --quick`` from outside the repo: same table as in the checkout."""
    outside = built["outside"]
    cli = built["venv"] / "bin" / "pneumo-env"
    _run([str(cli), "demo", "--quick", "--out", "installed"], outside, _clean_env())
    inside = built["tmp"] / "checkout"
    inside.mkdir()
    cmd = [sys.executable, "-m", "pneumo_env.cli", "demo", "--quick", "--out", "here"]
    _run(cmd, inside, _checkout_env())
    got = _rows(outside / "installed/comparison/rows.csv")
    want = _rows(inside / "here/comparison/rows.csv")
    from pneumo_env.demo import COMPARISON_POLICIES, DEMO_AGENTS

    expected = [*COMPARISON_POLICIES, *(f"agent:{n}" for n in DEMO_AGENTS)]
    assert list(dict.fromkeys(r["policy"] for r in got)) == expected
    assert got == want
    table = [
        [line for line in (d / "properties.md").read_text().splitlines() if line.startswith("|")]
        for d in (outside / "installed", inside / "here")
    ]
    assert len(table[0]) > 8 and table[0] == table[1]
