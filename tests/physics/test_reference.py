"""The fast integrator against the reference solver: the same equations by 1 µs fixed RK4."""

import dataclasses

import numpy as np
import pytest

from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.physics.reference_solver import (
    compare_to_reference,
    random_duty_sequence,
    reference_period,
    state_ranges,
)
from pneumo_env.plant import rest_state

TOL = 1e-3  # maximum error per state, as a fraction of the state's range (issue spec)
PHYSICAL = [j for j in range(L.N_STATE) if j not in (L.ARMED_SUP, L.ARMED_EXH)]


def _check(params, seed, n):
    duties = random_duty_sequence(np.random.default_rng(seed), n)
    res = compare_to_reference(params.to_array(), duties)
    worst = {L.STATE_NAMES[j]: float(res["error"][j]) for j in PHYSICAL}
    assert max(worst.values()) <= TOL, worst
    np.testing.assert_array_equal(res["openings_fast"], res["openings_ref"])
    assert res["openings_fast"].sum() > n / 4  # the sequence really exercised the valves
    p = res["states_ref"][:, L.P_CYL]
    assert p.max() - p.min() > 0.6 * (params.supply_pressure_pa - params.atmospheric_pressure_pa)
    return res


@pytest.mark.parametrize("seed", [0, 1])
def test_nominal_matches_reference(seed):
    _check(PlantParams(), seed, 150)


@pytest.mark.parametrize("off_phase", ["diode", "zero"])
def test_other_off_phases_match_reference(off_phase):
    v = dataclasses.replace(PlantParams().supply, off_phase=off_phase, coil_temperature_k=380.0)
    _check(PlantParams(supply=v, exhaust=v), 2, 120)


@pytest.mark.parametrize("leak_h", [0.0, 0.1])
def test_energy_consistent_coil_matches_reference(leak_h):
    """The quiet path and closed-form lift-off with L(0) of the gap law, and the back-EMF."""
    v = dataclasses.replace(
        PlantParams().supply, coil_model="energy_consistent", leakage_inductance_h=leak_h
    )
    _check(PlantParams(supply=v, exhaust=v), 4, 120)


def test_thermal_model_matches_reference():
    _check(PlantParams(thermal_model=True), 3, 120)


@pytest.mark.slow
@pytest.mark.parametrize("seed", [10, 11, 12])
def test_long_sequences_match_reference(seed):
    _check(PlantParams(), seed, 600)


@pytest.mark.slow
def test_reference_is_converged():
    """The reference itself: halving its step changes no state by more than TOL/10."""
    params = PlantParams()
    p = params.to_array()
    duties = random_duty_sequence(np.random.default_rng(5), 60)
    a = rest_state(params)
    b = a.copy()
    ca, cb = np.zeros(2, np.int64), np.zeros(2, np.int64)
    sa, sb = [], []
    for ds, de in duties:
        reference_period(a, p, ds, de, 1e-6, ca)
        reference_period(b, p, ds, de, 0.5e-6, cb)
        sa.append(a.copy())
        sb.append(b.copy())
    err = np.abs(np.array(sa) - np.array(sb)).max(axis=0) / state_ranges(p, np.array(sb))
    assert err[PHYSICAL].max() <= TOL / 10, err
    np.testing.assert_array_equal(ca, cb)
