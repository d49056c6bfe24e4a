"""scripts/make_driving_case.py: the shipped CSV regenerates bit for bit; members export."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np

from pneumo_env import benchmark as B
from pneumo_env import references as R

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "make_driving_case.py"


def _script():
    spec = importlib.util.spec_from_file_location("make_driving_case", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_default_run_rewrites_the_shipped_csv_byte_for_byte(tmp_path) -> None:
    out = _script().main(["--out", str(tmp_path / "dc.csv")])
    assert out.read_bytes() == R.driving_case_path().read_bytes()


def test_a_family_member_exports_and_replays(tmp_path, capsys) -> None:
    out = _script().main(
        ["--family", "driving_smooth", "--seed", "1000", "--duration", "60", "--dt", "0.02",
         "--out", str(tmp_path / "m.csv")]
    )  # fmt: skip
    assert "split: test" in capsys.readouterr().out
    replay = R.CsvProfile(str(out)).generate(np.random.default_rng(0), 3001, 0.02)
    member = B.get_family("driving_smooth").reference(1000, 3001, 0.02)
    np.testing.assert_allclose(replay, member, rtol=0, atol=5e-7)  # written with 6 decimals
    _script().main(["--family", "sine", "--seed", "10000", "--out", str(tmp_path / "s.csv")])
    assert "TRAIN seed" in capsys.readouterr().out
