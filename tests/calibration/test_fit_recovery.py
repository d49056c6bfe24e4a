"""Recovery of the static parameters (Table 3.2) from a synthetic bench log, and validation.

Tolerances (stated in docs/calibration.md): from a 24 s step log (1200 periods) with
0.05 mm Gaussian noise and 10-bit quantisation, of a plant whose static parameters are
perturbed by 20-30 %:

* C_d,sup and C_d,exh within 1 %;
* the magnetic strength A_p/x_0² within 3 % (A_p and x_0 alone trade off: |ρ| > 0.8);
* x_0 within 10 %, A_p within 20 %; k_p is only reported (weakly identifiable);
* the validation errors on a fresh random log at the level of the sensor noise: the mean
  (4.1) within 1.3× (+0.05 %) of the true plant's, the max (4.2) within 2× (+0.1 %).
"""

from __future__ import annotations

import numpy as np
import pytest

from pneumo_env.calibration import parameters as fp
from pneumo_env.calibration.fit import FitOptions, calibrate, covariance
from pneumo_env.calibration.generator import generate_log, perturb
from pneumo_env.calibration.logs import load_log
from pneumo_env.calibration.validation import relative_errors, validate_params


@pytest.fixture(scope="module")
def logs(log_dir, base_params):
    kw = {"period_s": base_params.period_s, "stroke_m": base_params.cylinder.stroke_m}
    return load_log(log_dir / "calibration.csv", **kw), load_log(log_dir / "validation.csv", **kw)


@pytest.fixture(scope="module")
def result(logs, base_params):
    return calibrate(logs[0], base_params, FitOptions(starts=3, seed=0))


def _truth(true_plant, result):
    return dict(
        zip(result.names, fp.base_values(true_plant[0], fp.resolve(result.names)), strict=True)
    )


def test_converged(result):
    assert result.converged, result.message
    assert result.status > 0
    assert np.isfinite(result.cost) and result.cost > 0


def test_discharge_coefficients_recovered(result, true_plant):
    truth = _truth(true_plant, result)
    for name in ("supply.discharge_coefficient", "exhaust.discharge_coefficient"):
        j = result.names.index(name)
        assert result.values[j] == pytest.approx(truth[name], rel=0.01), name


def test_magnetic_strength_recovered_but_not_its_parts(result, true_plant):
    truth = _truth(true_plant, result)
    k_true = truth["pole_area_m2"] / truth["air_gap_m"] ** 2
    (derived,) = result.derived()
    assert derived["fitted"] == pytest.approx(k_true, rel=0.03)
    ja, jx = result.names.index("pole_area_m2"), result.names.index("air_gap_m")
    assert abs(result.correlation[ja, jx]) > 0.8  # A_p and x_0 trade off
    assert result.values[jx] == pytest.approx(truth["air_gap_m"], rel=0.10)
    assert result.values[ja] == pytest.approx(truth["pole_area_m2"], rel=0.20)
    # the ratio is far better determined than A_p alone
    assert derived["rel_std"] < result.std[ja] / result.values[ja]


def test_standard_errors_and_correlation_well_formed(result):
    assert np.all(result.std > 0)
    c = result.correlation
    assert np.allclose(c, c.T) and np.allclose(np.diag(c), 1.0)
    assert np.all(np.abs(c) <= 1.0)


def test_validation_error_falls_to_noise_level(result, logs, true_plant, base_params):
    val = logs[1]
    fitted = validate_params(result.params, val)
    ideal = validate_params(true_plant[0], val)  # noise only
    nominal = validate_params(base_params, val)
    assert fitted.mean_relative_error <= 1.3 * ideal.mean_relative_error + 5e-4
    # the maximum is one sample: a pulse near a valve threshold may land differently
    assert fitted.max_relative_error <= 2.0 * ideal.max_relative_error + 1e-3
    assert nominal.mean_relative_error > 5 * fitted.mean_relative_error


def test_relative_errors_definition():
    y = np.array([0.0, 1.0, 2.0, 4.0])
    mean, mx = relative_errors(y, y + np.array([0.0, 0.4, -0.4, 0.0]))
    assert mean == pytest.approx(0.8 / 4 / 4) and mx == pytest.approx(0.1)
    with pytest.raises(ValueError, match="max y = 0"):
        relative_errors(np.zeros(3), np.zeros(3))


def test_covariance_formula():
    rng = np.random.default_rng(0)
    jac = rng.normal(size=(50, 3))
    cov, s2 = covariance(jac, cost=2.0)
    assert s2 == pytest.approx(2 * 2.0 / 47)
    assert np.allclose(cov, s2 * np.linalg.inv(jac.T @ jac))


def test_not_converged_flagged(logs, base_params):
    r = calibrate(
        logs[0],
        base_params,
        FitOptions(names=("supply.discharge_coefficient",), starts=1, max_nfev=1),
    )
    assert not r.converged and r.status == 0


def test_pressure_residuals(base_params):
    names = ("supply.discharge_coefficient", "exhaust.discharge_coefficient")
    true, _ = perturb(base_params, 3, list(names), (0.2, 0.3))
    log, _ = generate_log(true, 4, 600, "steps")
    r = calibrate(log, base_params, FitOptions(names=names, starts=1, use_pressure=True))
    assert r.converged and r.n_residuals == 2 * len(log)
    for v, name in zip(r.values, names, strict=True):
        sub, field = name.split(".")
        assert v == pytest.approx(getattr(getattr(true, sub), field), rel=0.01)


def test_log_without_pressure_column(base_params):
    """Position only, as the thesis's bench: the start is at rest after the exhaust preamble."""
    names = ("supply.discharge_coefficient", "exhaust.discharge_coefficient")
    true, _ = perturb(base_params, 5, list(names), (0.2, 0.3))
    log, _ = generate_log(true, 6, 600, "steps", with_pressure=False)
    assert log.pressure_pa is None
    r = calibrate(log, base_params, FitOptions(names=names, starts=1))
    assert r.converged
    for v, name in zip(r.values, names, strict=True):
        sub, field = name.split(".")
        assert v == pytest.approx(getattr(getattr(true, sub), field), rel=0.01)
