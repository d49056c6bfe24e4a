"""Calibration on data that cannot identify the parameters, partial output, progress.

* A log without excitation, with too few rows, or that never drives one valve is refused
  before any fitting (NotIdentifiableError; the CLI exits 2, writes no file, and removes a
  result an earlier run left at ``--out``).
* The rank check works at the stated resolution (1e-3 of the stroke) and the covariance of
  an unidentified parameter is infinite, not the pseudo-inverse's 0.
* Outputs are atomic: a write that fails half-way leaves the old file (or none), never a
  truncated one; ``make-logs`` on a full disk leaves no CSV; an unwritable ``--out`` fails
  before the fit.
* ``calibrate`` says before fitting how long the fit can take and reports each pass.
"""

from __future__ import annotations

import resource
import signal
import subprocess
import sys

import numpy as np
import pytest

from pneumo_env.calibration import identifiability as ident
from pneumo_env.calibration import parameters as fp
from pneumo_env.calibration.cli import main
from pneumo_env.calibration.fit import FitOptions, LogResiduals, calibrate, covariance
from pneumo_env.calibration.generator import generate_log
from pneumo_env.calibration.identifiability import NotIdentifiableError
from pneumo_env.calibration.logs import BenchLog, load_log, write_log
from pneumo_env.files import atomic_write

CD = "supply.discharge_coefficient,exhaust.discharge_coefficient"


@pytest.fixture(scope="module")
def steps_log(true_plant) -> BenchLog:
    log, _ = generate_log(true_plant[0], 21, 400, "steps")
    return log


def _variant(log: BenchLog, duties: np.ndarray, n: int | None = None, still: bool = False):
    n = len(log) if n is None else n
    pos = np.full(n, log.position_m[0]) if still else log.position_m[:n]
    return BenchLog(log.time_s[:n], duties[:n], pos, source="<variant>")


def test_log_without_duty_is_refused(steps_log, base_params):
    idle = _variant(steps_log, np.zeros_like(steps_log.duties), still=True)
    with pytest.raises(NotIdentifiableError, match="no valve is ever driven"):
        calibrate(idle, base_params)


def test_log_where_the_piston_never_moves_is_refused(steps_log, base_params):
    weak = _variant(steps_log, np.full_like(steps_log.duties, 0.05), still=True)
    with pytest.raises(NotIdentifiableError, match="does not move"):
        calibrate(weak, base_params)


@pytest.mark.parametrize("n", [10, 49])
def test_too_few_rows_are_refused(steps_log, base_params, n):
    short = _variant(steps_log, steps_log.duties, n)
    with pytest.raises(NotIdentifiableError, match=f"{n} rows are too few"):
        calibrate(short, base_params, FitOptions(names=(CD,)))


def test_a_valve_that_is_never_driven_is_named(steps_log, base_params):
    duties = steps_log.duties.copy()
    duties[:, 1] = 0.0  # the exhaust valve never opens: its C_d has no effect
    with pytest.raises(NotIdentifiableError) as err:
        calibrate(_variant(steps_log, duties), base_params, FitOptions(names=(CD,), starts=1))
    msg = str(err.value)
    assert "no measurable effect of exhaust.discharge_coefficient" in msg, msg
    assert "supply.discharge_coefficient," not in msg


def test_rank_check_tolerance_is_the_stated_resolution():
    stroke = 0.03
    sigma = ident.RESOLUTION_FRACTION * stroke
    rng = np.random.default_rng(0)
    q, _ = np.linalg.qr(rng.normal(size=(200, 3)))  # orthonormal columns: s = 1, 1, 1
    names = ["a", "b", "c"]
    for s_min, ok in ((1.01 * sigma, True), (0.99 * sigma, False)):
        jac = q * np.array([1.0, 0.5, s_min])
        assert (ident.rank_problem(jac, names, stroke) is None) is ok
    twin = np.column_stack([q[:, 0], q[:, 0], q[:, 1]])  # a and b move y identically
    msg = ident.rank_problem(twin, names, stroke)
    assert "·a" in msg and "·b" in msg and "cannot be told apart" in msg and "·c" not in msg


def test_documented_margin_on_the_test_log(log_dir, base_params):
    """identifiability.py states s_min/σ ≈ 25 for ``static`` on the 24 s step log."""
    log = load_log(log_dir / "calibration.csv", base_params.period_s, 0.03)
    fit = fp.resolve("static")
    lo, hi = fp.bounds(base_params, fit)
    jac = LogResiduals(base_params, fit, log).jacobian(np.zeros(len(fit)), 0.05, lo, hi)
    s_min = np.linalg.svd(jac, compute_uv=False)[-1]
    ratio = s_min / (ident.RESOLUTION_FRACTION * base_params.cylinder.stroke_m)
    assert 10.0 < ratio < 60.0, ratio


def test_covariance_of_an_unidentified_parameter_is_infinite():
    rng = np.random.default_rng(1)
    jac = np.column_stack([rng.normal(size=50), rng.normal(size=50), np.zeros(50)])
    cov, _ = covariance(jac, cost=1.0)
    assert np.isinf(cov[2, 2]) and np.all(np.isfinite(np.diag(cov)[:2]))


def test_progress_says_the_cost_before_fitting(steps_log, base_params):
    lines: list[str] = []
    fit = calibrate(
        steps_log, base_params, FitOptions(names=(CD,), starts=1, max_nfev=3), lines.append
    )
    assert fit.identifiable
    assert "one simulation of the log takes" in lines[0]
    assert "at most 18 simulations" in lines[0]  # 1 start × 2 passes × 3 × (2 + 1)
    assert any("start 1/1, coarse pass" in s for s in lines[1:])
    assert any("start 1/1, fine pass" in s for s in lines[1:])


# ------------------------------------------------------------------------- CLI and outputs
def _leftovers(out):
    stem = out.with_suffix("")
    return [
        p
        for p in (out, stem.with_suffix(".report.json"), stem.with_suffix(".report.md"))
        if p.exists()
    ]


def _stale(out):
    out.write_text("plant: {}\n# from an earlier run\n")
    out.with_suffix(".report.md").write_text("# converged (old)\n")


def test_unidentifiable_log_exits_2_and_removes_the_earlier_result(steps_log, tmp_path, capsys):
    idle = _variant(steps_log, np.zeros_like(steps_log.duties), still=True)
    write_log(idle, tmp_path / "idle.csv")
    out = tmp_path / "fitted.yaml"
    _stale(out)
    rc = main(["calibrate", "--log", str(tmp_path / "idle.csv"), "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1
    assert "no valve is ever driven" in err[0] and "removed" in err[0]
    assert _leftovers(out) == []


def test_failed_fit_removes_an_older_parameter_file(log_dir, tmp_path, capsys):
    out = tmp_path / "fitted.yaml"
    _stale(out)
    argv = ["calibrate", "--log", str(log_dir / "calibration.csv"), "--out", str(out)]
    rc = main([*argv, "--fit", CD, "--starts", "1", "--max-nfev", "1"])
    assert rc == 2 and not out.exists()
    err = capsys.readouterr().err
    assert "did not converge" in err and f"removed {out}" in err
    assert "NOT CONVERGED" in out.with_suffix(".report.md").read_text()  # this run's report


def test_unwritable_out_fails_before_the_fit(log_dir, tmp_path, monkeypatch, capsys):
    import pneumo_env.calibration.fit as fit_module

    def no_fit(*args, **kwargs):
        raise AssertionError("the fit started")

    monkeypatch.setattr(fit_module, "calibrate", no_fit)
    (tmp_path / "file").write_text("x")
    out = tmp_path / "file" / "fitted.yaml"
    rc = main(["calibrate", "--log", str(log_dir / "calibration.csv"), "--out", str(out)])
    assert rc == 2 and "cannot write the --out folder" in capsys.readouterr().err


def test_atomic_write_keeps_the_old_file_when_writing_fails(tmp_path):
    path = tmp_path / "table.csv"
    path.write_text("old, complete\n")
    with pytest.raises(RuntimeError), atomic_write(path) as fh:
        fh.write("new, half")
        raise RuntimeError("disk full")
    assert path.read_text() == "old, complete\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["table.csv"]


_LIMIT = 60_000


def _limit_file_size() -> None:  # pragma: no cover - runs in the child
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # EFBIG instead of being killed
    resource.setrlimit(resource.RLIMIT_FSIZE, (_LIMIT, _LIMIT))


def test_make_logs_on_a_full_disk_leaves_no_truncated_log(tmp_path):
    out = tmp_path / "logs"
    out.mkdir()
    for name in ("calibration", "validation"):  # an older set: must not be mixed with the new
        (out / f"{name}.csv").write_text("time_s,duty_supply,duty_exhaust,position_m\n")
    cmd = [sys.executable, "-m", "pneumo_env.calibration.cli", "make-logs", "--out", str(out)]
    cmd += ["--periods", "300", "--validation-periods", "3000", "--fit", CD]
    res = subprocess.run(
        cmd, capture_output=True, text=True, preexec_fn=_limit_file_size, timeout=600
    )
    errors = [s for s in res.stderr.splitlines() if "error:" in s]
    assert res.returncode == 2, res.stderr
    assert "Traceback" not in res.stderr and len(errors) == 1, res.stderr
    assert "File too large" in errors[0]
    assert sorted(p.name for p in out.iterdir()) == []  # no partial or mixed set, no temp files
