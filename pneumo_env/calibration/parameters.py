"""Which plant parameters a calibration fits, by name, and how a fit vector maps onto them.

A fit parameter is one log-factor θ_j: every field it names is set to ``base · exp(θ_j)``.
Names:

* a dotted field path, ``"supply.discharge_coefficient"``, ``"cylinder.piston_mass_kg"``;
* a bare valve field, ``"pole_area_m2"``: one factor *shared* by both valves, as the thesis
  does ("the same parameters are used for both the exhaust and the supply valve", 4.4);
* a thesis symbol (:data:`ALIASES`): ``A_p``, ``k_p``, ``x_0``, ``C_d_sup``, ``C_d_exh``,
  ``alpha_L``, ``b_p``, ``m_piston``;
* a group: ``static`` and ``dynamic`` (Table 3.2), ``all`` (both).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from pneumo_env.params import CylinderParams, PlantParams, SolverParams, ValveParams

VALVES = ("supply", "exhaust")
NESTED = {
    "supply": ValveParams,
    "exhaust": ValveParams,
    "cylinder": CylinderParams,
    "solver": SolverParams,
}

#: Table 3.2, static case: A_p, k_p, x_0 (shared by both valves), C_d,sup, C_d,exh.
STATIC = (
    "pole_area_m2",
    "spring_rate_n_per_m",
    "air_gap_m",
    "supply.discharge_coefficient",
    "exhaust.discharge_coefficient",
)
#: Table 3.2, dynamic case: α_L, b_p (shared by both valves), m_piston.
DYNAMIC = ("inductance_slope_h_per_m", "damping_n_s_per_m", "cylinder.piston_mass_kg")
GROUPS = {"static": STATIC, "dynamic": DYNAMIC, "all": STATIC + DYNAMIC}
ALIASES = {
    "A_p": "pole_area_m2",
    "k_p": "spring_rate_n_per_m",
    "x_0": "air_gap_m",
    "C_d_sup": "supply.discharge_coefficient",
    "C_d_exh": "exhaust.discharge_coefficient",
    "alpha_L": "inductance_slope_h_per_m",
    "b_p": "damping_n_s_per_m",
    "m_piston": "cylinder.piston_mass_kg",
}
DEFAULT_FACTOR_RANGE = (0.2, 5.0)


@dataclass(frozen=True)
class FitParameter:
    """One fitted log-factor and the fields it scales."""

    name: str
    paths: tuple[tuple[str | None, str], ...]
    """(sub-dataclass or None for PlantParams itself, field) pairs set by this parameter."""

    @property
    def unit(self) -> str:
        field = self.paths[0][1]
        for suffix, unit in (
            ("_m2", "m²"),
            ("_n_s_per_m", "N·s/m"),
            ("_n_per_m", "N/m"),
            ("_h_per_m", "H/m"),
            ("_kg", "kg"),
            ("_m", "m"),
            ("_pa", "Pa"),
        ):
            if field.endswith(suffix):
                return unit
        return "-"


def _fields(cls: type) -> set[str]:
    return {f.name for f in dataclasses.fields(cls)}


def resolve(names: str | list[str] | tuple[str, ...]) -> list[FitParameter]:
    """Parse fit names (comma-separated string or list) into :class:`FitParameter` objects.

    Raises:
        ValueError: an unknown name (the message lists the valid forms), or a duplicate.
    """
    if isinstance(names, str):
        names = [names]
    names = [s.strip() for n in names for s in n.split(",") if s.strip()]
    expanded: list[str] = []
    for n in names:
        expanded.extend(GROUPS.get(n, (ALIASES.get(n, n),)))
    out: list[FitParameter] = []
    valve_fields, plant_fields = _fields(ValveParams), _fields(PlantParams) - set(NESTED)
    for n in expanded:
        if "." in n:
            sub, field = n.split(".", 1)
            if sub not in NESTED or field not in _fields(NESTED[sub]):
                raise ValueError(
                    f"unknown fit parameter {n!r}: {sub!r} must be one of {sorted(NESTED)} and "
                    f"the field one of its fields"
                )
            paths: tuple = ((sub, field),)
        elif n in valve_fields:
            paths = tuple((v, n) for v in VALVES)
        elif n in plant_fields:
            paths = ((None, n),)
        else:
            raise ValueError(
                f"unknown fit parameter {n!r}; use a group {sorted(GROUPS)}, a thesis symbol "
                f"{sorted(ALIASES)}, a shared valve field {sorted(valve_fields)} or a dotted "
                "path such as 'supply.discharge_coefficient'"
            )
        if any(set(paths) & set(p.paths) for p in out):
            raise ValueError(f"fit parameter {n!r} overlaps another one in the list")
        out.append(FitParameter(n, paths))
    if not out:
        raise ValueError("no fit parameters given")
    return out


def _get(params: PlantParams, path: tuple[str | None, str]) -> float:
    sub, field = path
    obj = params if sub is None else getattr(params, sub)
    return float(getattr(obj, field))


def base_values(params: PlantParams, fit: list[FitParameter]) -> np.ndarray:
    """Value of the first field of each fit parameter in ``params`` (shape (p,))."""
    return np.array([_get(params, p.paths[0]) for p in fit])


def values(params: PlantParams, fit: list[FitParameter]) -> dict[str, float]:
    """The value of every fitted field, keyed by its dotted path."""
    out = {}
    for p in fit:
        for path in p.paths:
            out[".".join(s for s in path if s)] = _get(params, path)
    return out


def apply(params: PlantParams, fit: list[FitParameter], theta: np.ndarray) -> PlantParams:
    """``params`` with every field of parameter j scaled by exp(θ_j) (validated again)."""
    subs: dict[str | None, dict[str, float]] = {}
    for p, t in zip(fit, theta, strict=True):
        f = math.exp(float(t))
        for path in p.paths:
            subs.setdefault(path[0], {})[path[1]] = _get(params, path) * f
    top = subs.pop(None, {})
    for sub, changes in subs.items():
        top[sub] = dataclasses.replace(getattr(params, sub), **changes)
    return dataclasses.replace(params, **top)


def bounds(
    params: PlantParams, fit: list[FitParameter], factor_range: tuple[float, float] | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Bounds on θ: the factor range, tightened by the physical limits of each field.

    C_d stays below 0.999 and x_0 above 1.05 · stroke (the force (2.13) is singular at
    x_0 = x_p,max).

    Raises:
        ValueError: a fitted field whose base value is not positive (log-space fit).
    """
    lo_f, hi_f = factor_range or DEFAULT_FACTOR_RANGE
    lo = np.full(len(fit), math.log(lo_f))
    hi = np.full(len(fit), math.log(hi_f))
    for j, p in enumerate(fit):
        for path in p.paths:
            v = _get(params, path)
            if not v > 0.0:
                raise ValueError(
                    f"fit parameter {p.name!r}: base value {path}={v!r} must be > 0 "
                    "(parameters are fitted as log-factors)"
                )
            if path[1] == "discharge_coefficient":
                hi[j] = min(hi[j], math.log(0.999 / v))
            if path[1] == "air_gap_m":
                stroke = getattr(params, path[0]).stroke_m
                lo[j] = max(lo[j], math.log(1.05 * stroke / v))
    return lo, hi
