"""The index contracts of ``physics/layout.py`` are consistent.

Every position a kernel reads is a named constant there; these tests check that the
names describe a layout that can exist: slots distinct and in range, per-valve tuples
one entry per valve, the state table matching ``STATE_NAMES``, every guard slot named.
"""

from __future__ import annotations

import pytest

from pneumo_env.physics import layout as L

VALVES = ("supply", "exhaust")


def _ints(prefix: str, exclude: tuple[str, ...] = ()) -> dict[str, int]:
    return {
        n: getattr(L, n)
        for n in dir(L)
        if n.startswith(prefix) and n not in exclude and type(getattr(L, n)) is int
    }


def _tuples(prefix: str) -> dict[str, tuple]:
    return {
        n: getattr(L, n)
        for n in dir(L)
        if n.startswith(prefix) and isinstance(getattr(L, n), tuple)
    }


def test_per_valve_tuples_are_tuples_of_ints_one_per_valve() -> None:
    """Global tuples of ints are what numba freezes into compile-time constants."""
    names = [
        "VALVE_CURRENT", "VALVE_LIFT", "VALVE_VELOCITY", "VALVE_ARMED", "VALVE_BLOCK",
        "VALVE_MODE", "VALVE_BLOCKED", "G_SEAT", "G_LIFT_OFF", "G_RELEASE", "G_FULL_LIFT",
        "G_COIL_ZERO", "G_OPEN_THRESHOLD", "TRACE_VOLTAGE",
    ]  # fmt: skip
    for name in names:
        t = getattr(L, name)
        assert isinstance(t, tuple) and len(t) == L.N_VALVES, name
        assert all(type(v) is int for v in t), name
    assert (L.SUPPLY, L.EXHAUST) == (0, 1) and L.N_VALVES == 2


def test_state_slots_distinct_in_range_and_named() -> None:
    slots = {
        "I_SUP": L.I_SUP, "X_SUP": L.X_SUP, "V_SUP": L.V_SUP, "I_EXH": L.I_EXH,
        "X_EXH": L.X_EXH, "V_EXH": L.V_EXH, "X_CYL": L.X_CYL, "V_CYL": L.V_CYL,
        "P_CYL": L.P_CYL, "T_GAS": L.T_GAS, "ARMED_SUP": L.ARMED_SUP, "ARMED_EXH": L.ARMED_EXH,
    }  # fmt: skip
    assert sorted(slots.values()) == list(range(L.N_STATE))
    assert len(L.STATE_NAMES) == L.N_STATE == len(set(L.STATE_NAMES))
    per_valve = [L.VALVE_CURRENT, L.VALVE_LIFT, L.VALVE_VELOCITY, L.VALVE_ARMED]
    flat = [s for t in per_valve for s in t]
    assert len(set(flat)) == len(flat) and all(0 <= s < L.N_STATE for s in flat)
    for k, valve in enumerate(VALVES):
        assert L.STATE_NAMES[L.VALVE_CURRENT[k]] == f"{valve}_current_a"
        assert L.STATE_NAMES[L.VALVE_LIFT[k]] == f"{valve}_lift_m"
        assert L.STATE_NAMES[L.VALVE_VELOCITY[k]] == f"{valve}_velocity_m_s"
        assert L.STATE_NAMES[L.VALVE_ARMED[k]] == f"{valve}_armed"
    assert L.STATE_NAMES[L.X_CYL] == "piston_position_m"
    assert L.STATE_NAMES[L.V_CYL] == "piston_velocity_m_s"
    assert L.STATE_NAMES[L.P_CYL] == "cylinder_pressure_pa"
    assert L.STATE_NAMES[L.T_GAS] == "gas_temperature_k"


def test_guard_slots_distinct_cover_every_slot_below_n_guards() -> None:
    scalars = _ints("G_")
    tuples = _tuples("G_")
    flat = list(scalars.values()) + [s for t in tuples.values() for s in t]
    assert len(flat) == len(set(flat)), "two guards share a slot"
    assert all(0 <= s < L.N_GUARDS for s in flat)
    assert sorted(flat) == list(range(L.N_GUARDS)), "a guard slot has no name"
    assert L.INACTIVE > 1e100  # larger than any physical guard value


@pytest.mark.parametrize("k", [0, 1])
def test_guard_order_keeps_ties_as_before(k: int) -> None:
    """Ties go to the lower slot; the split of the old shared slots kept their order."""
    assert L.G_SEAT[k] < L.G_LIFT_OFF[k] < L.G_RELEASE[k] < L.G_FULL_LIFT[k]
    assert L.G_FULL_LIFT[0] < L.G_SEAT[1]
    assert L.G_FULL_LIFT[1] < L.G_PISTON_BREAKAWAY < L.G_PISTON_LOW_STOP
    assert L.G_PISTON_LOW_STOP < L.G_PISTON_HIGH_STOP < L.G_PISTON_REVERSAL < L.G_COIL_ZERO[k]
    assert L.G_COIL_ZERO[1] < L.G_KARNOPP_EXIT < L.G_OPEN_THRESHOLD[0] < L.G_OPEN_THRESHOLD[1]


def test_parameter_slots_distinct_and_below_n_params() -> None:
    vp = _ints("VP_")
    pc = _ints("PC_", exclude=("PC_BASE",))
    assert sorted(vp.values()) == list(range(L.NV))
    assert sorted(pc.values()) == list(range(L.PC_BASE, L.N_PARAMS))
    assert L.VALVE_BLOCK == (L.SUPPLY_BLOCK, L.EXHAUST_BLOCK) == (0, L.NV)
    slots = [base + v for base in L.VALVE_BLOCK for v in vp.values()] + list(pc.values())
    assert len(slots) == len(set(slots)) == L.N_PARAMS
    assert all(0 <= s < L.N_PARAMS for s in slots)


def test_mode_slots_and_values() -> None:
    modes = _ints("M_")
    assert sorted(modes.values()) == list(range(L.N_MODES))
    assert L.VALVE_MODE == (L.M_SUP, L.M_EXH)
    assert L.VALVE_BLOCKED == (L.M_BLOCK_SUP, L.M_BLOCK_EXH)
    assert len({L.FLYING, L.SEATED, L.OPEN}) == 3


def test_trace_columns() -> None:
    cols = [L.TRACE_TIME, *range(L.TRACE_STATE, L.TRACE_STATE + L.N_STATE), *L.TRACE_VOLTAGE]
    assert sorted(cols) == list(range(L.N_TRACE_COLS))
