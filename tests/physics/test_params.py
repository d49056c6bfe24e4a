"""Validation, serialisation and flattening of the parameter dataclasses (pneumo_env.params).

Every field of every parameter class must reject an impossible value with a
``ValueError`` that names the field and the offending value. The tables below
must cover every dataclass field (a test checks that), so a new field without a
rejection case fails here.
"""

from __future__ import annotations

import dataclasses
import math
import re

import numpy as np
import pytest

import pneumo_env.params as params_mod
from pneumo_env.params import (
    MU_0,
    OFF_PHASES,
    CylinderParams,
    PlantParams,
    SolverParams,
    ValveParams,
)
from pneumo_env.physics import layout as L
from pneumo_env.plant import Plant

NAN = math.nan
INF = math.inf

# field -> impossible values. ``inf`` is listed wherever the field has a finite
# upper bound or where an infinite value is rejected by a cross-field check.
VALVE_BAD: dict[str, list] = {
    "coil_resistance_ohm": [0.0, -100.0, NAN, -INF, "100"],
    "reference_temperature_k": [0.0, -300.0, NAN, -INF, INF],
    "resistance_temp_coeff_per_k": [-1e-3, 0.2, NAN, INF],
    "coil_temperature_k": [0.0, -5.0, 1500.0, NAN, INF],
    "inductance_h": [0.0, -0.1, NAN, -INF],
    "inductance_slope_h_per_m": [-1.0, NAN, -INF],
    "turns": [0.0, -10.0, NAN, -INF],
    "pole_area_m2": [0.0, -1e-5, NAN, -INF],
    "air_gap_m": [0.0, -1e-3, NAN, -INF],
    "stroke_m": [0.0, -1e-4, NAN, -INF, INF],
    "plunger_mass_kg": [0.0, -5e-3, NAN, -INF],
    "spring_rate_n_per_m": [-1.0, NAN, -INF],
    "spring_preload_n": [-1.0, NAN, -INF],
    "damping_n_s_per_m": [-0.1, NAN, -INF],
    "orifice_diameter_m": [0.0, -2e-3, NAN, -INF],
    "discharge_coefficient": [0.0, 1.01, 2.0, -0.5, NAN, INF],
    "off_phase": ["bogus", "Diode", "", None],
    "diode_drop_v": [-0.7, 200.0, NAN, INF],
    "clamp_voltage_v": [0.0, -30.0, 2000.0, NAN, INF],
    "open_threshold_fraction": [0.0, 1.0, -0.1, 1.5, NAN, INF],
    "coil_model": ["bogus", "Thesis", "energy-consistent", "", None],
    "leakage_inductance_h": [-0.1, 2e3, NAN, INF],
}

CYLINDER_BAD: dict[str, list] = {
    "piston_area_m2": [0.0, -1e-3, NAN, -INF],
    "stroke_m": [0.0, -0.03, NAN, -INF],
    "piston_mass_kg": [0.0, -0.25, NAN, -INF],
    "spring_rate_n_per_m": [-1.0, NAN, -INF],
    "spring_preload_n": [-1.0, NAN, -INF],
    "static_friction_n": [-1.0, NAN, -INF],
    "coulomb_friction_n": [-1.0, NAN, -INF],
    "viscous_friction_n_s_per_m": [-1.0, NAN, -INF],
    "karnopp_band_m_s": [0.0, -1e-4, NAN, -INF],
    "dead_volume_m3": [0.0, -1e-6, NAN, -INF],
    "heat_conductance_w_per_k": [-0.1, NAN, -INF],
}

SOLVER_BAD: dict[str, list] = {
    "fine_step_s": [0.0, -1e-4, 1e-9, 3e-3, NAN, INF],
    "piston_step_s": [0.0, -1e-4, 1e-9, 3e-3, NAN, INF],
    "coarse_step_s": [0.0, -1e-3, 1e-9, 6e-3, NAN, INF],
}

PLANT_BAD: dict[str, list] = {
    "supply": [None, CylinderParams(), {"coil_resistance_ohm": 100.0}],
    "exhaust": [None, SolverParams(), "valve"],
    "cylinder": [None, ValveParams(), 1.0],
    "supply_pressure_pa": [0.5e5, 1.013e5, 0.0, -8e5, 2e7, NAN, INF],
    "atmospheric_pressure_pa": [0.0, -1e5, NAN, INF, 2e7],
    "air_temperature_k": [0.0, -293.0, 5000.0, NAN, INF],
    "gas_constant_j_per_kg_k": [0.0, -287.0, NAN, INF],
    "heat_capacity_ratio": [1.0, 0.9, 2.5, NAN, INF],
    "pwm_voltage_v": [0.0, -28.0, 5000.0, NAN, INF],
    "pwm_frequency_hz": [0.0, -50.0, 0.01, 1e5, NAN, INF],
    "psi_linear_above": [0.5, 1.0, 1.5, NAN, INF],
    "thermal_model": [1, 0, "yes", None, 1.0],
    "solver": [None, ValveParams(), 1e-3],
}


# Known gaps, kept visible for the lead (strict: they fail loudly once fixed).
KNOWN_BAD_MESSAGES: dict = {}  # none left: check_range rejects ±inf since the fix


def _cases(cls, table):
    out = []
    for f, vs in table.items():
        for v in vs:
            reason = KNOWN_BAD_MESSAGES.get((cls.__name__, f, repr(v)))
            marks = [pytest.mark.xfail(strict=True, reason=reason)] if reason else []
            out.append(pytest.param(cls, f, v, id=f"{cls.__name__}.{f}={v!r}", marks=marks))
    return out


ALL_CASES = (
    _cases(ValveParams, VALVE_BAD)
    + _cases(CylinderParams, CYLINDER_BAD)
    + _cases(SolverParams, SOLVER_BAD)
    + _cases(PlantParams, PLANT_BAD)
)


def _value_text(value) -> str:
    """How the value must appear in the message: its repr, or its class for composite values."""
    if isinstance(value, (ValveParams, CylinderParams, SolverParams)):
        return type(value).__name__
    return repr(value)


@pytest.mark.parametrize(
    ("cls", "table"),
    [
        (ValveParams, VALVE_BAD),
        (CylinderParams, CYLINDER_BAD),
        (SolverParams, SOLVER_BAD),
        (PlantParams, PLANT_BAD),
    ],
    ids=lambda x: x.__name__ if isinstance(x, type) else "",
)
def test_rejection_table_covers_every_field(cls, table):
    names = {f.name for f in dataclasses.fields(cls)}
    assert set(table) == names, (
        f"missing: {sorted(names - set(table))}, extra: {sorted(set(table) - names)}"
    )
    assert all(table[n] for n in names)


@pytest.mark.parametrize(("cls", "field", "value"), ALL_CASES)
def test_impossible_value_rejected_naming_field_and_value(cls, field, value):
    with pytest.raises(ValueError) as err:
        cls(**{field: value})
    msg = str(err.value)
    assert field in msg, msg
    assert _value_text(value) in msg, msg


@pytest.mark.parametrize("cls", [ValveParams, CylinderParams, SolverParams, PlantParams])
def test_defaults_are_valid(cls):
    cls()  # must not raise


@pytest.mark.parametrize("value", [True, False])
def test_bool_is_not_a_number(value):
    with pytest.raises(ValueError, match="turns"):
        ValveParams(turns=value)


@pytest.mark.parametrize("gap_factor", [1.0, 0.5, 1e-3])
def test_air_gap_must_exceed_plunger_stroke(gap_factor):
    stroke = ValveParams().stroke_m
    gap = stroke * gap_factor
    with pytest.raises(ValueError) as err:
        ValveParams(air_gap_m=gap)
    msg = str(err.value)
    assert "air_gap_m" in msg and repr(gap) in msg and "stroke_m" in msg
    ValveParams(air_gap_m=stroke * 1.001)  # just above the stroke is fine


@pytest.mark.parametrize("off_phase", OFF_PHASES)
def test_every_known_off_phase_is_accepted(off_phase):
    v = ValveParams(off_phase=off_phase)
    assert v.off_voltage_v() <= 0.0


def test_coil_temperature_with_non_positive_resistance_rejected():
    v = ValveParams()
    t_zero = v.reference_temperature_k - 1.0 / v.resistance_temp_coeff_per_k  # R_c = 0 by (5.1)
    assert t_zero > 0.0  # the nominal α puts it at a physical (if cold) temperature
    for t in (t_zero, 0.5 * t_zero, t_zero - 1.0):
        with pytest.raises(ValueError) as err:
            ValveParams(coil_temperature_k=t)
        msg = str(err.value)
        assert "coil_temperature_k" in msg and repr(t) in msg
    ok = ValveParams(coil_temperature_k=t_zero + 1.0)
    assert ok.coil_resistance_at_temperature_ohm > 0.0


def test_coulomb_friction_above_static_rejected():
    c = CylinderParams()
    bad = c.static_friction_n * 1.5
    with pytest.raises(ValueError) as err:
        CylinderParams(coulomb_friction_n=bad)
    assert "coulomb_friction_n" in str(err.value) and repr(bad) in str(err.value)


def test_solver_fine_step_above_coarse_rejected():
    with pytest.raises(ValueError, match="coarse_step_s"):
        SolverParams(fine_step_s=1e-3, coarse_step_s=5e-4)
    with pytest.raises(ValueError, match="coarse_step_s"):
        SolverParams(piston_step_s=1e-3, coarse_step_s=5e-4)


@pytest.mark.parametrize("which", ["supply", "exhaust"])
def test_preload_below_pressure_force_at_full_supply_rejected(which):
    base = PlantParams()
    v = getattr(base, which)
    dp = base.supply_pressure_pa - base.atmospheric_pressure_pa
    f_prs = v.orifice_area_m2 * dp  # (2.14) at full supply pressure
    for preload in (0.0, 0.5 * f_prs, f_prs):
        with pytest.raises(ValueError) as err:
            PlantParams(**{which: dataclasses.replace(v, spring_preload_n=preload)})
        msg = str(err.value)
        assert f"{which}.spring_preload_n" in msg and repr(preload) in msg
    PlantParams(**{which: dataclasses.replace(v, spring_preload_n=1.01 * f_prs)})


def test_preload_check_uses_the_supply_pressure():
    """A preload that holds at nominal supply pressure is rejected once the supply rises."""
    base = PlantParams()
    v = base.supply
    preload = v.spring_preload_n
    p_open = base.atmospheric_pressure_pa + preload / v.orifice_area_m2  # force balance
    if p_open >= 1e7:
        pytest.skip("preload holds against any allowed supply pressure")
    with pytest.raises(ValueError, match="spring_preload_n"):
        PlantParams(supply_pressure_pa=p_open * 1.01)


# Fields whose range is [lo, inf]: check_range admits +inf there. The contract tested
# below: +inf is either rejected naming the field, or the plant still runs finite.
# INF_KNOWN lists the fields that currently break that contract, with how.
INF_KNOWN: dict = {}  # none left: check_range rejects +inf everywhere


def _inf_cases():
    out = []
    for cls in (ValveParams, CylinderParams):
        for f in dataclasses.fields(cls):
            if not isinstance(getattr(cls(), f.name), float):
                continue
            reason = INF_KNOWN.get((cls.__name__, f.name))
            marks = []
            if reason:
                reason = f"{cls.__name__}.{f.name}{reason}"
                marks = [pytest.mark.xfail(strict=True, reason=reason)]
            out.append(pytest.param(cls, f.name, id=f"{cls.__name__}.{f.name}", marks=marks))
    return out


@pytest.mark.parametrize(("cls", "field"), _inf_cases())
def test_infinite_value_rejected_or_harmless(cls, field):
    try:
        obj = cls(**{field: INF})
        key = "supply" if cls is ValveParams else "cylinder"
        pp = PlantParams(**{key: obj})
    except ValueError as err:
        assert field in str(err), str(err)
        return
    plant = Plant(pp)
    for ds, de in [(0.5, 0.0)] * 5 + [(0.0, 0.5)] * 5:
        plant.step(ds, de)
    assert np.all(np.isfinite(plant.state))


def test_replace_revalidates():
    with pytest.raises(ValueError, match="supply_pressure_pa"):
        PlantParams().replace(supply_pressure_pa=-1.0)


def test_frozen():
    p = PlantParams()
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.supply_pressure_pa = 1.0  # type: ignore[misc]


# ------------------------------------------------------------------------- from_dict / YAML
def test_from_dict_unknown_top_level_key():
    with pytest.raises(ValueError, match="no_such_field"):
        PlantParams.from_dict({"no_such_field": 1.0})


@pytest.mark.parametrize("block", ["supply", "exhaust", "cylinder", "solver"])
def test_from_dict_unknown_nested_key(block):
    with pytest.raises(ValueError) as err:
        PlantParams.from_dict({block: {"bogus_knob": 1.0}})
    assert "bogus_knob" in str(err.value) and block in str(err.value)


def test_from_dict_nested_value_must_be_mapping():
    with pytest.raises(ValueError, match="cylinder"):
        PlantParams.from_dict({"cylinder": 3.0})


def test_from_dict_partial_keeps_other_fields():
    p = PlantParams.from_dict({"supply": {"coil_temperature_k": 350.0}, "thermal_model": True})
    base = PlantParams()
    assert p.supply.coil_temperature_k == 350.0
    assert p.supply.coil_resistance_ohm == base.supply.coil_resistance_ohm
    assert p.exhaust == base.exhaust and p.cylinder == base.cylinder
    assert p.thermal_model is True


def test_from_dict_validates_values():
    with pytest.raises(ValueError, match="discharge_coefficient"):
        PlantParams.from_dict({"exhaust": {"discharge_coefficient": 1.5}})


def _non_default() -> PlantParams:
    return PlantParams(
        supply=ValveParams(coil_temperature_k=353.15, off_phase="clamp", discharge_coefficient=0.7),
        exhaust=ValveParams(
            off_phase="zero",
            inductance_slope_h_per_m=0.0,
            coil_model="energy_consistent",
            leakage_inductance_h=0.05,
        ),
        cylinder=CylinderParams(static_friction_n=55.5, dead_volume_m3=2.1e-5),
        supply_pressure_pa=9.1e5,
        thermal_model=True,
        solver=SolverParams(coarse_step_s=5e-4),
    )


@pytest.mark.parametrize("make", [PlantParams, _non_default], ids=["nominal", "non_default"])
def test_yaml_round_trip(tmp_path, make):
    p = make()
    path = tmp_path / "plant.yaml"
    p.to_yaml(path)
    q = PlantParams.from_yaml(path)
    assert q == p
    assert np.array_equal(q.to_array(), p.to_array())


def test_from_dict_round_trip():
    p = _non_default()
    assert PlantParams.from_dict(p.to_dict()) == p


def test_from_yaml_without_plant_key(tmp_path):
    path = tmp_path / "bare.yaml"
    path.write_text("supply_pressure_pa: 700000.0\ncylinder:\n  stroke_m: 0.025\n")
    q = PlantParams.from_yaml(path)
    assert q.supply_pressure_pa == 7e5 and q.cylinder.stroke_m == 0.025


def test_from_yaml_unknown_key(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("plant:\n  cylinder:\n    stroke_mm: 30\n")
    with pytest.raises(ValueError, match="stroke_mm"):
        PlantParams.from_yaml(path)


# ------------------------------------------------------------------------- to_array / layout
def _layout_constants(prefix: str) -> dict[str, int]:
    return {
        n: getattr(L, n)
        for n in dir(L)
        if n.startswith(prefix) and isinstance(getattr(L, n), int) and n != "PC_BASE"
    }


def test_layout_valve_block_is_a_permutation():
    vp = _layout_constants("VP_")
    assert len(vp) == L.NV
    assert sorted(vp.values()) == list(range(L.NV))


def test_layout_common_block_is_a_permutation():
    pc = _layout_constants("PC_")
    assert len(pc) == L.N_PARAMS - L.PC_BASE
    assert sorted(pc.values()) == list(range(L.PC_BASE, L.N_PARAMS))
    assert L.PC_BASE == 2 * L.NV
    assert L.VALVE_BLOCK == (0, L.NV)


def test_layout_state_names():
    assert len(L.STATE_NAMES) == L.N_STATE
    names = "I_SUP X_SUP V_SUP I_EXH X_EXH V_EXH X_CYL V_CYL P_CYL T_GAS ARMED_SUP ARMED_EXH"
    assert sorted(getattr(L, n) for n in names.split()) == list(range(L.N_STATE))


def _source_names(func) -> list[str]:
    import inspect

    src = inspect.getsource(func)
    return re.findall(r"\bL\.((?:VP|PC)_[A-Z0-9_]+)\b", src)


def test_to_array_writes_each_layout_slot_exactly_once_in_source():
    """Each VP_* appears once in the per-valve loop, each PC_* once in the common block."""
    used = _source_names(PlantParams.to_array)
    vp = _layout_constants("VP_")
    pc = _layout_constants("PC_")
    for name in list(vp) + list(pc):
        assert used.count(name) == 1, f"{name} used {used.count(name)} times in to_array"
    assert set(used) <= set(vp) | set(pc)


class _NaNZerosNumpy:
    """Numpy stand-in whose ``zeros`` starts from NaN, so an unwritten slot stays visible."""

    def __getattr__(self, name):
        return getattr(np, name)

    calls = 0

    def zeros(self, shape, dtype=float):
        type(self).calls += 1
        return np.full(shape, np.nan, dtype=dtype)


@pytest.mark.parametrize("make", [PlantParams, _non_default], ids=["nominal", "non_default"])
def test_to_array_writes_every_slot(monkeypatch, make):
    p = make()
    monkeypatch.setattr(params_mod, "np", _NaNZerosNumpy())
    calls = _NaNZerosNumpy.calls
    arr = p.to_array()
    monkeypatch.undo()
    assert _NaNZerosNumpy.calls == calls + 1, "to_array no longer starts from np.zeros"
    unwritten = [i for i in range(L.N_PARAMS) if not np.isfinite(arr[i])]
    assert not unwritten, f"slots never written: {unwritten}"
    ref = p.to_array()
    assert ref.dtype == np.float64 and ref.shape == (L.N_PARAMS,)
    assert np.array_equal(arr, ref)


def _expected_array(pp: PlantParams) -> dict[int, float]:
    """Every slot of to_array, computed here from the thesis formulas."""
    g = pp.heat_capacity_ratio
    exp: dict[int, float] = {}
    for base, v in zip((0, L.NV), (pp.supply, pp.exhaust), strict=True):
        r_c = v.coil_resistance_ohm * (
            1 + v.resistance_temp_coeff_per_k * (v.coil_temperature_k - v.reference_temperature_k)
        )
        off_v = {"diode": -v.diode_drop_v, "clamp": -v.clamp_voltage_v, "zero": 0.0}[v.off_phase]
        exp.update(
            {
                base + L.VP_R_COIL: r_c,  # (5.1)
                base + L.VP_L0: v.inductance_h,
                base + L.VP_ALPHA_L: v.inductance_slope_h_per_m,
                base + L.VP_K_MAG: MU_0 * v.pole_area_m2 * v.turns**2 / 2,  # (2.13)
                base + L.VP_X0: v.air_gap_m,
                base + L.VP_X_MAX: v.stroke_m,
                base + L.VP_MASS: v.plunger_mass_kg,
                base + L.VP_K_SPRING: v.spring_rate_n_per_m,
                base + L.VP_F_PRELOAD: v.spring_preload_n,
                base + L.VP_DAMPING: v.damping_n_s_per_m,
                base + L.VP_A_ORIFICE: math.pi * v.orifice_diameter_m**2 / 4,  # (2.14)
                base + L.VP_CIRCUMFERENCE: math.pi * v.orifice_diameter_m,  # (2.16)
                base + L.VP_CD: v.discharge_coefficient,
                base + L.VP_V_ON: pp.pwm_voltage_v,
                base + L.VP_V_OFF: off_v,
                base + L.VP_OFF_BLOCKS: 0.0 if v.off_phase == "zero" else 1.0,
                base + L.VP_OPEN_THRESHOLD: v.open_threshold_fraction * v.stroke_m,
                base + L.VP_COIL_MODEL: 1.0 if v.coil_model == "energy_consistent" else 0.0,
                base + L.VP_L_LEAK: v.leakage_inductance_h,
                # seated inductance: (2.7) at x = 0, or the gap law μ0·N²·A_p/x_0 + L_leak
                base + L.VP_L_SEATED: (
                    v.leakage_inductance_h + MU_0 * v.turns**2 * v.pole_area_m2 / v.air_gap_m
                    if v.coil_model == "energy_consistent"
                    else v.inductance_h
                ),
            }
        )
    c = pp.cylinder
    pr_lin = pp.psi_linear_above
    exp.update(
        {
            L.PC_P_SUP: pp.supply_pressure_pa,
            L.PC_P_ATM: pp.atmospheric_pressure_pa,
            L.PC_T_AIR: pp.air_temperature_k,
            L.PC_R_GAS: pp.gas_constant_j_per_kg_k,
            L.PC_GAMMA: g,
            L.PC_PSI_LIN: pr_lin,
            L.PC_PR_CRIT: (2 / (g + 1)) ** (g / (g - 1)),  # (2.18)
            L.PC_PSI_CHOKED: math.sqrt(g * (2 / (g + 1)) ** ((g + 1) / (g - 1))),  # (2.20)
            L.PC_PSI_AT_LIN: math.sqrt(
                2 * g / (g - 1) * (pr_lin ** (2 / g) - pr_lin ** ((g + 1) / g))
            ),
            L.PC_EXP_A: 2 / g,
            L.PC_EXP_B: (g + 1) / g,
            L.PC_PSI_COEF: 2 * g / (g - 1),
            L.PC_A_CYL: c.piston_area_m2,
            L.PC_X_CYL_MAX: c.stroke_m,
            L.PC_M_PISTON: c.piston_mass_kg,
            L.PC_K_CYL: c.spring_rate_n_per_m,
            L.PC_F_CYL_PRELOAD: c.spring_preload_n,
            L.PC_F_STATIC: c.static_friction_n,
            L.PC_F_COULOMB: c.coulomb_friction_n,
            L.PC_B_VISCOUS: c.viscous_friction_n_s_per_m,
            L.PC_DV_KARNOPP: c.karnopp_band_m_s,
            L.PC_V_DEAD: c.dead_volume_m3,
            L.PC_THERMAL: 1.0 if pp.thermal_model else 0.0,
            L.PC_HEAT_CONDUCTANCE: c.heat_conductance_w_per_k,
            L.PC_CV: pp.gas_constant_j_per_kg_k / (g - 1),
            L.PC_PERIOD: 1 / pp.pwm_frequency_hz,
            L.PC_H_FINE: pp.solver.fine_step_s,
            L.PC_H_COARSE: pp.solver.coarse_step_s,
            L.PC_H_PISTON: pp.solver.piston_step_s,
        }
    )
    return exp


@pytest.mark.parametrize("make", [PlantParams, _non_default], ids=["nominal", "non_default"])
def test_to_array_every_slot_has_the_right_value(make):
    pp = make()
    arr = pp.to_array()
    exp = _expected_array(pp)
    assert sorted(exp) == list(range(L.N_PARAMS))  # the expectation covers every slot
    for i, e in exp.items():
        assert arr[i] == pytest.approx(e, rel=1e-12, abs=0.0), f"slot {i}"


def test_to_array_zero_slots_are_only_the_legitimate_ones():
    """At the nominal set, a slot may be zero only where its source value is zero."""
    pp = PlantParams()
    arr = pp.to_array()
    exp = _expected_array(pp)
    zero = {i for i in range(L.N_PARAMS) if arr[i] == 0.0}
    legit = {i for i, e in exp.items() if e == 0.0}
    assert zero == legit
    # Only flags, the off-phase drive and slopes/conductances may legitimately be zero;
    # everything else (masses, areas, pressures, resistances, steps) must be positive.
    may_be_zero = {L.PC_THERMAL, L.PC_HEAT_CONDUCTANCE}
    for base in L.VALVE_BLOCK:
        may_be_zero |= {base + L.VP_ALPHA_L, base + L.VP_V_OFF, base + L.VP_OFF_BLOCKS}
        may_be_zero |= {base + L.VP_K_SPRING, base + L.VP_DAMPING}
        may_be_zero |= {base + L.VP_COIL_MODEL, base + L.VP_L_LEAK}
    may_be_zero |= {L.PC_K_CYL, L.PC_F_CYL_PRELOAD, L.PC_F_STATIC, L.PC_F_COULOMB}
    may_be_zero |= {L.PC_B_VISCOUS}
    assert legit <= may_be_zero, sorted(legit - may_be_zero)


def test_to_array_valve_blocks_are_not_swapped():
    pp = PlantParams(
        supply=ValveParams(coil_temperature_k=400.0), exhaust=ValveParams(turns=3000.0)
    )
    arr = pp.to_array()
    assert arr[L.VP_R_COIL] > arr[L.NV + L.VP_R_COIL]
    assert arr[L.VP_K_MAG] > arr[L.NV + L.VP_K_MAG]


# ------------------------------------------------------------------------- thesis example (5.1)
def test_thesis_resistance_example_5_1():
    """Thesis 5.2, eq. (5.1): 100 Ω copper at 300 K rises to 143.3 Ω at 400 K."""
    v = ValveParams(
        coil_resistance_ohm=100.0, reference_temperature_k=300.0, coil_temperature_k=400.0
    )
    assert abs(v.coil_resistance_at_temperature_ohm - 143.3) < 0.1
    pp = PlantParams(supply=v)
    assert abs(pp.to_array()[L.VP_R_COIL] - 143.3) < 0.1
    cold = ValveParams(
        coil_resistance_ohm=100.0, reference_temperature_k=300.0, coil_temperature_k=300.0
    )
    assert cold.coil_resistance_at_temperature_ohm == 100.0


def test_resistance_increases_with_temperature():
    rs = [
        ValveParams(coil_temperature_k=t).coil_resistance_at_temperature_ohm
        for t in (250.0, 300.0, 350.0, 400.0)
    ]
    assert all(a < b for a, b in zip(rs, rs[1:], strict=False))


# ------------------------------------------------------------------------- Plant.step duties
@pytest.mark.parametrize("bad", [-0.01, 1.01, -1.0, 2.0, NAN, INF, -INF, "half", None])
@pytest.mark.parametrize("arg", ["duty_supply", "duty_exhaust"])
def test_plant_step_rejects_bad_duty(arg, bad):
    plant = Plant()
    before = plant.state.copy()
    kwargs = {"duty_supply": 0.0, "duty_exhaust": 0.0, arg: bad}
    with pytest.raises(ValueError) as err:
        plant.step(**kwargs)
    assert arg in str(err.value)
    assert np.array_equal(plant.state, before, equal_nan=True)
    assert plant.time_s == 0.0


@pytest.mark.parametrize("duty", [0, 1, 0.0, 1.0, 0.5, np.float32(0.25)])
def test_plant_step_accepts_valid_duty(duty):
    plant = Plant()
    res = plant.step(duty, 0.0)
    assert res.substeps >= 0
    assert plant.time_s == pytest.approx(plant.params.period_s)
