"""Property tests: random valid plants under random duty sequences stay physical.

Invariants, checked after every period *and* at every recorded substep:

* every state entry finite;
* 0.5·P_atm <= P_cyl <= P_sup·(1 + P_TOL_REL): the cylinder is fed from the
  supply and vented to the atmosphere, so its pressure lies between them. The
  lower margin allows expansion of a piston that is still moving when the
  exhaust has emptied the volume; the upper tolerance P_TOL_REL = 0.1 % of P_sup
  allows a transient compression by a returning piston before reverse flow through
  the supply valve relieves it, and RK4 round-off. (In 800 random cases the
  observed range was P_atm <= P_cyl <= P_sup exactly.)
* 0 <= x_cyl <= x_cyl,max and 0 <= x_p <= x_p,max (end stops, (2.15), (2.23));
* 0 <= i <= U/R·(1 + 1e-9): the coil current never reverses (diode / clamp stop
  at zero; the 0 V off-phase decays towards zero) nor exceeds its steady state;
* T_gas > 0 and openings >= 0.

Reproducible in CI: derandomized, no example database.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pneumo_env.params import OFF_PHASES, PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.plant import Plant, rest_state

P_TOL_REL = 1e-3  # upper pressure tolerance, fraction of the supply pressure (<= 1 kPa)
I_TOL_REL = 1e-9  # coil current tolerance above U/R

SETTINGS = settings(
    max_examples=25,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)

duty = st.one_of(
    st.sampled_from([0.0, 1.0]),
    st.floats(min_value=0.0, max_value=1.0, allow_nan=False, allow_infinity=False),
)
duty_pair = st.one_of(
    st.tuples(duty, duty),  # includes both valves open at once
    st.tuples(duty, st.just(0.0)),
    st.tuples(st.just(0.0), duty),
    st.just((1.0, 1.0)),
)
duty_sequence = st.lists(duty_pair, min_size=20, max_size=60)


def _max_supply(base: PlantParams) -> float:
    """10 bar, or less if a (retuned) valve preload could not hold the valve shut there."""
    p_hold = min(
        base.atmospheric_pressure_pa + v.spring_preload_n / v.orifice_area_m2
        for v in (base.supply, base.exhaust)
    )
    return min(10e5, 0.999 * p_hold)


@st.composite
def plant_params(draw) -> PlantParams:
    base = PlantParams()
    valves = []
    for v in (base.supply, base.exhaust):
        valves.append(
            dataclasses.replace(
                v,
                coil_temperature_k=draw(st.floats(250.0, 400.0)),
                off_phase=draw(st.sampled_from(OFF_PHASES)),
                discharge_coefficient=draw(st.floats(0.5, 0.9)),
            )
        )
    c = base.cylinder
    scale = draw(st.floats(0.5, 2.0))
    cyl = dataclasses.replace(
        c,
        static_friction_n=c.static_friction_n * scale,
        coulomb_friction_n=c.coulomb_friction_n * scale,
        viscous_friction_n_s_per_m=c.viscous_friction_n_s_per_m * scale,
    )
    return dataclasses.replace(
        base,
        supply=valves[0],
        exhaust=valves[1],
        cylinder=cyl,
        supply_pressure_pa=draw(st.floats(5e5, _max_supply(base))),
        thermal_model=draw(st.booleans()),
    )


def _check_states(states: np.ndarray, pp: PlantParams, where: str) -> None:
    """Assert the invariants on an (n, N_STATE) block of states."""
    assert np.all(np.isfinite(states)), f"{where}: non-finite state"
    pc = states[:, L.P_CYL]
    p_lo = 0.5 * pp.atmospheric_pressure_pa
    p_hi = pp.supply_pressure_pa * (1.0 + P_TOL_REL)
    assert pc.min() >= p_lo, f"{where}: pressure {pc.min():.1f} Pa below 0.5·P_atm"
    assert pc.max() <= p_hi, f"{where}: pressure {pc.max():.1f} Pa above supply {p_hi:.1f}"
    x = states[:, L.X_CYL]
    assert x.min() >= 0.0 and x.max() <= pp.cylinder.stroke_m, f"{where}: piston out of stroke"
    for k, v in enumerate((pp.supply, pp.exhaust)):
        lift = states[:, L.VALVE_LIFT[k]]
        assert lift.min() >= 0.0 and lift.max() <= v.stroke_m, f"{where}: valve {k} lift"
        cur = states[:, L.VALVE_CURRENT[k]]
        i_max = pp.pwm_voltage_v / v.coil_resistance_at_temperature_ohm * (1.0 + I_TOL_REL)
        assert cur.min() >= 0.0, f"{where}: valve {k} coil current {cur.min()!r} < 0"
        assert cur.max() <= i_max, f"{where}: valve {k} coil current {cur.max()!r} > U/R"
    assert states[:, L.T_GAS].min() > 0.0, f"{where}: gas temperature"


def _run(pp: PlantParams, duties, position_frac: float) -> None:
    plant = Plant(pp)
    c = pp.cylinder
    # Start at rest where the spring balance pressure does not exceed the supply.
    f_max = (pp.supply_pressure_pa - pp.atmospheric_pressure_pa) * c.piston_area_m2
    x_reach = (
        (f_max - c.spring_preload_n) / c.spring_rate_n_per_m
        if c.spring_rate_n_per_m
        else c.stroke_m
    )
    x_reach = min(max(x_reach, 0.0), c.stroke_m)
    plant.reset(rest_state(pp, position_frac * x_reach))
    _check_states(plant.state[None, :], pp, "initial")
    for n, (ds, de) in enumerate(duties):
        res = plant.step(float(ds), float(de), trace=True)
        where = f"period {n} duties ({ds!r}, {de!r})"
        assert np.all(res.openings >= 0), where
        assert res.substeps >= 0, where
        if res.trace is not None and len(res.trace):
            _check_states(res.trace[:, 1 : 1 + L.N_STATE], pp, where + " (substeps)")
        _check_states(plant.state[None, :], pp, where)


@SETTINGS
@given(pp=plant_params(), duties=duty_sequence, position_frac=st.sampled_from([0.0, 0.5, 1.0]))
def test_random_duties_stay_physical(pp, duties, position_frac):
    _run(pp, duties, position_frac)


@SETTINGS
@given(
    pp=plant_params(),
    duties=st.lists(
        st.sampled_from([(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)]), min_size=20, max_size=60
    ),
)
def test_extreme_duties_stay_physical(pp, duties):
    """Only the corners 0 and 1 exactly: full fill, full vent, both open, both shut."""
    _run(pp, duties, 0.0)


@SETTINGS
@given(pp=plant_params(), seq=duty_sequence)
def test_deterministic(pp, seq):
    """Same parameters, same duties, same start: bit-identical end state."""
    a, b = Plant(pp), Plant(pp)
    for ds, de in seq[:20]:
        a.step(float(ds), float(de))
        b.step(float(ds), float(de))
    assert np.array_equal(a.state, b.state)
