"""Physical parameters of the actuator: frozen, validated dataclasses with SI units.

The thesis publishes no numbers. Every default below carries its unit and its
provenance; "ref. set" marks a value taken from the independent starting set in
``shared/reference/parameters.md`` and verified here by
``tests/physics/test_thesis_properties.py``; ``docs/parameters.md`` has the same table.
An impossible value raises :class:`~pneumo_env.errors.UserError` (a ``ValueError``)
naming the field, the value and the allowed range (validators: :mod:`pneumo_env.validation`;
files and mappings are read by the strict loader :mod:`pneumo_env.loading`).
``PlantParams.to_array()`` converts once into the flat float64 vector the numba kernels
read (positions named in :mod:`pneumo_env.physics.layout`).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pneumo_env.errors import UserError
from pneumo_env.files import atomic_write
from pneumo_env.loading import from_mapping, read_mapping
from pneumo_env.physics import layout as L
from pneumo_env.validation import check_bool, check_choice, check_range

__all__ = [
    "MU_0",
    "OFF_PHASES",
    "CylinderParams",
    "PlantParams",
    "SolverParams",
    "ValveParams",
    "check_range",
    "nominal",
]

MU_0 = 4e-7 * math.pi  # H/m, vacuum permeability (thesis (2.12))
OFF_PHASES = ("diode", "clamp", "zero")
COIL_MODELS = ("thesis", "energy_consistent")


def _check_fields(obj: Any, limits: dict[str, tuple]) -> None:
    owner = type(obj).__name__
    for name, lim in limits.items():
        check_range(owner, name, getattr(obj, name), *lim)


@dataclass(frozen=True, slots=True)
class ValveParams:
    """One 2/2 on/off solenoid valve (thesis 2.3). Supply and exhaust each carry their own (5.6)."""

    coil_resistance_ohm: float = 100.0
    """R_0 [Ω] at ``reference_temperature_k``. Thesis 5.2 example; 7.8 W at 28 V."""
    reference_temperature_k: float = 300.0
    """T_0 [K] at which R_0 holds. Thesis 5.2 example."""
    resistance_temp_coeff_per_k: float = 4.33e-3
    """α [1/K] of (5.1). Implied by the thesis: 100 Ω at 300 K -> 143.3 Ω at 400 K."""
    coil_temperature_k: float = 300.0
    """T_c [K], coil temperature (5.1). Default = T_0 (cold coil, 27 °C)."""
    inductance_h: float = 0.46
    """L_0 [H] of (2.7), plunger seated. Fitted: τ = L_0/R_0 = 4.6 ms (ref. set)."""
    inductance_slope_h_per_m: float = 100.0
    """α_L [H/m] of (2.7): +11 % inductance over the plunger stroke. Fitted (ref. set)."""
    turns: float = 4050.0
    """N [-], coil turns in (2.13). Effective value fitted (with d_o, F_pld, x_p,max) to the
    opening-threshold duties of thesis 6.6.1 and the five openings of 5.4 (v1; v0: 4400, ref.
    set)."""
    pole_area_m2: float = 7.85e-5
    """A_p [m²] of (2.13). Ø10 mm plunger (ref. set)."""
    air_gap_m: float = 2.6e-3
    """x_0 [m] of (2.12): effective gap at x_p = 0 (gap + iron path + fringing). Fitted."""
    stroke_m: float = 0.475e-3
    """x_p,max [m]. Near d_o/4 (the curtain area π·d_o·x equals the port area); fitted to thesis
    6.6.1 and 5.4 (v1; v0: 0.5 mm = d_o/4 of the ref. set)."""
    plunger_mass_kg: float = 5e-3
    """m_p [kg] of (2.15). Steel armature ≈ Ø10×10 mm (ref. set)."""
    spring_rate_n_per_m: float = 500.0
    """k_p [N/m] of (2.15). Assumed; the thresholds are insensitive to it (ref. set)."""
    spring_preload_n: float = 4.90
    """F_pld [N] of (2.15). Above the 2.71 N pressure force at 7.2 bar ΔP (the valve stays shut
    unpowered); fitted to thesis 6.6.1 and 5.4 (v1; v0: 4.6 N, ref. set)."""
    damping_n_s_per_m: float = 0.8
    """b_p [N·s/m] of (2.15). Fitted (ref. set)."""
    orifice_diameter_m: float = 2.19e-3
    """d_o [m] of (2.14), (2.16). Small 2/2 valve class; fitted to thesis 6.6.1 and 5.4 (the
    pressure area against the magnet sets how much the opening duty moves with pressure)
    (v1; v0: 2.0 mm, ref. set)."""
    discharge_coefficient: float = 0.8
    """C_d [-] of (2.19). Sharp-edged poppet, literature 0.6-0.85. The thesis fits C_d,sup and
    C_d,exh separately (Table 3.2): supply 0.8; the nominal exhaust valve has 0.64, fitted to
    the five openings of thesis 5.4 (v1; v0: 0.8 for both)."""
    off_phase: str = "clamp"
    """Coil drive in the PWM off-phase (5.7): ``"diode"`` free-wheel diode, the coil sees
    −``diode_drop_v`` until its current reaches zero (slow decay); ``"clamp"`` no diode, the
    output stage clamps the coil at −``clamp_voltage_v`` until zero (fast decay, the thesis's
    bench set-up, the nominal); ``"zero"`` the literal 0 V of (2.28a)."""
    diode_drop_v: float = 0.7
    """Forward drop [V] of the free-wheel diode. Thesis 5.7."""
    clamp_voltage_v: float = 10.0
    """Coil voltage magnitude [V] while the output stage clamps it without a diode. Fitted to
    thesis 5.1 (measured with the diode removed): the valve no longer re-closes above 81-86 %
    duty at 50 Hz. Equivalent to a ≈38 V drain clamp on the 28 V supply."""
    open_threshold_fraction: float = 0.05
    """Lift [fraction of stroke] above which a seated plunger counts as one opening."""
    coil_model: str = "thesis"
    """Coil circuit and inductance law. ``"thesis"`` (nominal): (2.7)-(2.8), L = L_0 + α_L·x_p
    with the back-EMF i·dL/dt dropped, force (2.13); not energy-consistent (at full current
    the magnet does ≈ 6.9 mJ of work per stroke that the circuit never supplies).
    ``"energy_consistent"``: one law L(x_p) = L_leak + μ0·N²·A_p/(x_0 − x_p), the flux
    linkage N·B·A_p of (2.12) over i as (2.4) defines L, with the full (2.6)
    u = R·i + L·di/dt + i·(dL/dx_p)·ẋ_p and the force ½·i²·dL/dx_p, which is (2.13)
    unchanged; L_0 and α_L are then unused. docs/model.md has the derivation."""
    leakage_inductance_h: float = 0.0
    """L_leak [H]: flux that links the coil but not the air gap (no force; x-independent).
    ``coil_model="energy_consistent"`` only. Not in the thesis; 0 for want of data, which
    gives L = 0.73 H seated and 0.91 H at full lift with the nominal N, A_p, x_0."""

    def __post_init__(self) -> None:
        inf = math.inf
        _check_fields(
            self,
            {
                "coil_resistance_ohm": (0.0, inf, True),
                "reference_temperature_k": (0.0, inf, True),
                "resistance_temp_coeff_per_k": (0.0, 0.1),
                "coil_temperature_k": (0.0, 1000.0, True),
                "inductance_h": (0.0, inf, True),
                "inductance_slope_h_per_m": (0.0, inf),
                "turns": (0.0, inf, True),
                "pole_area_m2": (0.0, inf, True),
                "air_gap_m": (0.0, inf, True),
                "stroke_m": (0.0, inf, True),
                "plunger_mass_kg": (0.0, inf, True),
                "spring_rate_n_per_m": (0.0, inf),
                "spring_preload_n": (0.0, inf),
                "damping_n_s_per_m": (0.0, inf),
                "orifice_diameter_m": (0.0, inf, True),
                "discharge_coefficient": (0.0, 1.0, True),
                "diode_drop_v": (0.0, 100.0),
                "clamp_voltage_v": (0.0, 1000.0, True),
                "open_threshold_fraction": (0.0, 1.0, True, True),
                "leakage_inductance_h": (0.0, 1e3),
            },
        )
        if self.air_gap_m <= self.stroke_m:
            raise UserError(
                f"ValveParams.air_gap_m={self.air_gap_m!r} must exceed stroke_m={self.stroke_m!r} "
                "(x_0 > x_p,max, else the force (2.13) is singular inside the stroke)"
            )
        check_choice("ValveParams", "off_phase", self.off_phase, OFF_PHASES)
        check_choice("ValveParams", "coil_model", self.coil_model, COIL_MODELS)
        if self.coil_resistance_at_temperature_ohm <= 0.0:
            raise UserError(
                f"ValveParams.coil_temperature_k={self.coil_temperature_k!r} gives a non-positive "
                f"resistance by (5.1); allowed range ({self.min_coil_temperature_k:.1f}, 1000]"
            )

    @property
    def min_coil_temperature_k(self) -> float:
        return self.reference_temperature_k - 1.0 / max(self.resistance_temp_coeff_per_k, 1e-300)

    @property
    def coil_resistance_at_temperature_ohm(self) -> float:
        """R_c = R_0·(1 + α·(T_c − T_0)), (5.1) [Ω]."""
        return self.coil_resistance_ohm * (
            1.0
            + self.resistance_temp_coeff_per_k
            * (self.coil_temperature_k - self.reference_temperature_k)
        )

    @property
    def magnetic_constant(self) -> float:
        """μ0·A_p·N²/2 of (2.13) [N·m²/A²]."""
        return MU_0 * self.pole_area_m2 * self.turns**2 / 2.0

    @property
    def orifice_area_m2(self) -> float:
        """π(d_o/2)² of (2.14) [m²]."""
        return math.pi * (self.orifice_diameter_m / 2.0) ** 2

    @property
    def energy_consistent(self) -> bool:
        """True for ``coil_model="energy_consistent"``."""
        return self.coil_model == "energy_consistent"

    def inductance_at_h(self, lift_m: float) -> float:
        """L(x_p) [H] of the selected coil model: (2.7), or L_leak + μ0·N²·A_p/(x_0 − x_p)."""
        if self.energy_consistent:
            return self.leakage_inductance_h + 2.0 * self.magnetic_constant / (
                self.air_gap_m - lift_m
            )
        return self.inductance_h + self.inductance_slope_h_per_m * lift_m

    def off_voltage_v(self) -> float:
        """Coil voltage in the off-phase while current flows [V]."""
        return {"diode": -self.diode_drop_v, "clamp": -self.clamp_voltage_v, "zero": 0.0}[
            self.off_phase
        ]


@dataclass(frozen=True, slots=True)
class CylinderParams:
    """Spring-return single-acting cylinder (thesis 2.4)."""

    piston_area_m2: float = 1.963e-3
    """A_cyl [m²] of (2.23). Ø50 mm bore, typical truck EGR/exhaust-brake cylinder."""
    stroke_m: float = 30e-3
    """x_cyl,max [m]. Typical EGR butterfly actuator stroke."""
    piston_mass_kg: float = 0.25
    """m_piston [kg] of (2.23): piston + rod + linkage + 1/3 spring (ref. set)."""
    spring_rate_n_per_m: float = 31.2e3
    """k_cyl [N/m] of (2.23). Fitted to the 'five openings' fact of thesis 5.4 and the
    full-stroke opening duties of 6.6.1 (v1; v0: 27 kN/m, ref. set)."""
    spring_preload_n: float = 194.0
    """F_cylpld [N] of (2.23). Fitted to thesis 5.5 (P_cyl ≈ 2·P_atm with the piston at
    x = 0): the spring balance pressure there, P_atm + F_cylpld/A_cyl, is 2.0 bar. With static
    friction a piston at rest at x = 0 leaves it only at P_atm + (F_cylpld + F_s)/A_cyl =
    2.205 bar."""
    static_friction_n: float = 40.0
    """F_s [N] of (2.24). Estimate for seals + shaft: ±0.20 bar hysteresis (ref. set)."""
    coulomb_friction_n: float = 30.0
    """F_c [N], Coulomb part of F(v) = F_c·sgn(v) + b·v in (2.24). An addition: the thesis's
    F(v) is viscous only (0 restores it); without it friction would drop from F_s to b·Δv on
    leaving the Karnopp band. Estimate (ref. set)."""
    viscous_friction_n_s_per_m: float = 150.0
    """Viscous part of F(v) [N·s/m] in (2.24). b/(2√(k_cyl·m)) = 0.91; ≈ 0.6 with the gas
    stiffness at mid stroke (ref. set)."""
    karnopp_band_m_s: float = 1e-4
    """Δv [m/s] of (2.24). Modelling choice (thesis: Karnopp [5])."""
    dead_volume_m3: float = 15e-6
    """V_d [m³] of (2.27): hose + end clearance; 10-25 cm³ changes little (ref. set)."""
    heat_conductance_w_per_k: float = 0.15
    """h·A [W/K] gas-to-wall, thermal model of 5.3 only. Chosen: gas thermal time constant
    m·c_v/(h·A) ≈ 1 s at mid stroke, the slow pressure recovery of Figure 5.5."""

    def __post_init__(self) -> None:
        inf = math.inf
        _check_fields(
            self,
            {
                "piston_area_m2": (0.0, inf, True),
                "stroke_m": (0.0, inf, True),
                "piston_mass_kg": (0.0, inf, True),
                "spring_rate_n_per_m": (0.0, inf),
                "spring_preload_n": (0.0, inf),
                "static_friction_n": (0.0, inf),
                "coulomb_friction_n": (0.0, inf),
                "viscous_friction_n_s_per_m": (0.0, inf),
                "karnopp_band_m_s": (0.0, inf, True),
                "dead_volume_m3": (0.0, inf, True),
                "heat_conductance_w_per_k": (0.0, inf),
            },
        )
        if self.coulomb_friction_n > self.static_friction_n:
            raise UserError(
                f"CylinderParams.coulomb_friction_n={self.coulomb_friction_n!r} must not exceed "
                f"static_friction_n={self.static_friction_n!r} (allowed range [0, F_s])"
            )


@dataclass(frozen=True, slots=True)
class SolverParams:
    """Substep lengths of the hybrid RK4 integrator (see ``physics/integrator.py``)."""

    fine_step_s: float = 100e-6
    """Substep [s] while a plunger is in flight."""
    piston_step_s: float = 150e-6
    """Substep [s] while the piston slides and both plungers rest on a stop."""
    coarse_step_s: float = 1e-3
    """Substep [s] while only the coil currents and the pressure move."""

    def __post_init__(self) -> None:
        _check_fields(
            self,
            {
                "fine_step_s": (1e-8, 2e-3),
                "piston_step_s": (1e-8, 2e-3),
                "coarse_step_s": (1e-8, 5e-3),
            },
        )
        if self.fine_step_s > self.coarse_step_s or self.piston_step_s > self.coarse_step_s:
            raise UserError(
                f"SolverParams.coarse_step_s={self.coarse_step_s!r} must be at least fine_step_s="
                f"{self.fine_step_s!r} and piston_step_s={self.piston_step_s!r}"
            )


@dataclass(frozen=True, slots=True)
class PlantParams:
    """Everything the plant needs: both valves, the cylinder, the supply and the PWM."""

    supply: ValveParams = field(default_factory=ValveParams)
    exhaust: ValveParams = field(default_factory=lambda: ValveParams(discharge_coefficient=0.64))
    cylinder: CylinderParams = field(default_factory=CylinderParams)
    supply_pressure_pa: float = 8.2e5
    """P_sup [Pa], absolute. Thesis 2.1: 8.2 bar, taken as absolute (the thesis does not say).
    Read as gauge (9.213e5 Pa) the supply opening thresholds fall by 1.4 points
    (docs/model.md)."""
    atmospheric_pressure_pa: float = 1.013e5
    """P_atm [Pa]. Standard atmosphere."""
    air_temperature_k: float = 293.15
    """T_air [K] of (2.19), (2.27): supply air and, in the thermal model, wall temperature."""
    gas_constant_j_per_kg_k: float = 287.0
    """R [J/(kg·K)], specific gas constant of dry air."""
    heat_capacity_ratio: float = 1.4
    """γ = c_p/c_v [-] of air; gives P_cr = 0.528 (2.18)."""
    pwm_voltage_v: float = 28.0
    """PWM high level [V] (2.28a), (6.2): 28 V."""
    pwm_frequency_hz: float = 50.0
    """PWM frequency [Hz]; one env step is one period. Thesis 2.2: 50 Hz."""
    psi_linear_above: float = 0.99
    """Pressure ratio above which Ψ is linearised (2.22), Figure 2.11."""
    thermal_model: bool = False
    """Gas-temperature state with wall heat exchange (5.3). Default isothermal, as (2.25)."""
    solver: SolverParams = field(default_factory=SolverParams)

    def __post_init__(self) -> None:
        for name, cls in (
            ("supply", ValveParams),
            ("exhaust", ValveParams),
            ("cylinder", CylinderParams),
            ("solver", SolverParams),
        ):
            if not isinstance(getattr(self, name), cls):
                raise UserError(
                    f"PlantParams.{name} must be a {cls.__name__}, got {getattr(self, name)!r}"
                )
        _check_fields(
            self,
            {
                "atmospheric_pressure_pa": (0.0, 1e7, True),
                "air_temperature_k": (0.0, 2000.0, True),
                "gas_constant_j_per_kg_k": (0.0, 1e5, True),
                "heat_capacity_ratio": (1.0, 2.0, True),
                "pwm_voltage_v": (0.0, 1000.0, True),
                "pwm_frequency_hz": (0.1, 1000.0),
                "psi_linear_above": (0.9, 1.0, False, True),
            },
        )
        check_range(
            "PlantParams",
            "supply_pressure_pa",
            self.supply_pressure_pa,
            self.atmospheric_pressure_pa,
            1e7,
            True,
        )
        check_bool("PlantParams", "thermal_model", self.thermal_model)
        dp_max = self.supply_pressure_pa - self.atmospheric_pressure_pa
        for name in ("supply", "exhaust"):
            v = getattr(self, name)
            if v.spring_preload_n <= v.orifice_area_m2 * dp_max:
                raise UserError(
                    f"PlantParams.{name}.spring_preload_n={v.spring_preload_n!r} N must exceed the "
                    f"pressure force {v.orifice_area_m2 * dp_max:.3f} N at full supply pressure "
                    "(2.14): the normally closed valve would open unpowered"
                )

    # ----------------------------------------------------------------- derived
    @property
    def period_s(self) -> float:
        return 1.0 / self.pwm_frequency_hz

    @property
    def rest_pressure_pa(self) -> float:
        """Pressure that just balances spring preload at x = 0 (thesis 5.5: ≈ 2 bar) [Pa].

        Static friction holds a piston at rest there until P_atm + (F_cylpld + F_s)/A_cyl.
        """
        c = self.cylinder
        return self.atmospheric_pressure_pa + c.spring_preload_n / c.piston_area_m2

    def replace(self, **changes: Any) -> PlantParams:
        """A copy with fields changed (validated again)."""
        return dataclasses.replace(self, **changes)

    def to_array(self) -> np.ndarray:
        """The flat float64 parameter vector of :mod:`pneumo_env.physics.layout`."""
        p = np.zeros(L.N_PARAMS)
        for base, v in zip(L.VALVE_BLOCK, (self.supply, self.exhaust), strict=True):
            p[base + L.VP_R_COIL] = v.coil_resistance_at_temperature_ohm
            p[base + L.VP_L0] = v.inductance_h
            p[base + L.VP_ALPHA_L] = v.inductance_slope_h_per_m
            p[base + L.VP_K_MAG] = v.magnetic_constant
            p[base + L.VP_X0] = v.air_gap_m
            p[base + L.VP_X_MAX] = v.stroke_m
            p[base + L.VP_MASS] = v.plunger_mass_kg
            p[base + L.VP_K_SPRING] = v.spring_rate_n_per_m
            p[base + L.VP_F_PRELOAD] = v.spring_preload_n
            p[base + L.VP_DAMPING] = v.damping_n_s_per_m
            p[base + L.VP_A_ORIFICE] = v.orifice_area_m2
            p[base + L.VP_CIRCUMFERENCE] = math.pi * v.orifice_diameter_m
            p[base + L.VP_CD] = v.discharge_coefficient
            p[base + L.VP_V_ON] = self.pwm_voltage_v
            p[base + L.VP_V_OFF] = v.off_voltage_v()
            p[base + L.VP_OFF_BLOCKS] = 0.0 if v.off_phase == "zero" else 1.0
            p[base + L.VP_OPEN_THRESHOLD] = v.open_threshold_fraction * v.stroke_m
            p[base + L.VP_COIL_MODEL] = 1.0 if v.energy_consistent else 0.0
            p[base + L.VP_L_LEAK] = v.leakage_inductance_h
            p[base + L.VP_L_SEATED] = v.inductance_at_h(0.0)
        g = self.heat_capacity_ratio
        c = self.cylinder
        p[L.PC_P_SUP] = self.supply_pressure_pa
        p[L.PC_P_ATM] = self.atmospheric_pressure_pa
        p[L.PC_T_AIR] = self.air_temperature_k
        p[L.PC_R_GAS] = self.gas_constant_j_per_kg_k
        p[L.PC_GAMMA] = g
        p[L.PC_PSI_LIN] = self.psi_linear_above
        p[L.PC_PR_CRIT] = (2.0 / (g + 1.0)) ** (g / (g - 1.0))  # (2.18)
        p[L.PC_PSI_CHOKED] = math.sqrt(g * (2.0 / (g + 1.0)) ** ((g + 1.0) / (g - 1.0)))  # (2.20)
        p[L.PC_EXP_A] = 2.0 / g
        p[L.PC_EXP_B] = (g + 1.0) / g
        p[L.PC_PSI_COEF] = 2.0 * g / (g - 1.0)
        pr = self.psi_linear_above
        p[L.PC_PSI_AT_LIN] = math.sqrt(
            2.0 * g / (g - 1.0) * (pr ** (2.0 / g) - pr ** ((g + 1.0) / g))
        )
        p[L.PC_A_CYL] = c.piston_area_m2
        p[L.PC_X_CYL_MAX] = c.stroke_m
        p[L.PC_M_PISTON] = c.piston_mass_kg
        p[L.PC_K_CYL] = c.spring_rate_n_per_m
        p[L.PC_F_CYL_PRELOAD] = c.spring_preload_n
        p[L.PC_F_STATIC] = c.static_friction_n
        p[L.PC_F_COULOMB] = c.coulomb_friction_n
        p[L.PC_B_VISCOUS] = c.viscous_friction_n_s_per_m
        p[L.PC_DV_KARNOPP] = c.karnopp_band_m_s
        p[L.PC_V_DEAD] = c.dead_volume_m3
        p[L.PC_THERMAL] = 1.0 if self.thermal_model else 0.0
        p[L.PC_HEAT_CONDUCTANCE] = c.heat_conductance_w_per_k
        p[L.PC_CV] = self.gas_constant_j_per_kg_k / (g - 1.0)
        p[L.PC_PERIOD] = self.period_s
        p[L.PC_H_FINE] = self.solver.fine_step_s
        p[L.PC_H_COARSE] = self.solver.coarse_step_s
        p[L.PC_H_PISTON] = self.solver.piston_step_s
        return p

    # ------------------------------------------------------------ dict / YAML
    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any], base: PlantParams | None = None) -> PlantParams:
        """Build from a (possibly partial) nested mapping on top of ``base`` (default nominal).

        Raises:
            UserError: (a ``ValueError``) an unknown key (the message lists the valid ones),
                a value of the wrong type or out of range.
        """
        return from_mapping(cls, data, base=base or cls())

    @classmethod
    def from_yaml(cls, path: str | Path) -> PlantParams:
        """Load a params file: the fields under a top-level ``plant:`` key, or at the top.

        Raises:
            UserError: the file is missing, binary, invalid YAML, empty or not a mapping, or
                a field is unknown or invalid; the message names the file or the field.
        """
        return cls.from_dict(read_mapping(path, "PlantParams", section="plant"))

    def to_yaml(self, path: str | Path) -> None:
        """Write ``{"plant": fields}`` to ``path`` (atomically)."""
        import yaml

        with atomic_write(path) as fh:
            yaml.safe_dump({"plant": self.to_dict()}, fh, sort_keys=False)


PLANT_VERSIONS = ("v0", "v1")
"""Versions of the nominal plant. A plant with different dynamics is a new environment version
(Gymnasium's rule): the ``-v0`` IDs run v0, the ``-v1`` IDs v1 (the dataclass defaults)."""
LATEST_PLANT_VERSION = "v1"

V0_VALVE = {
    "turns": 4400.0,
    "orifice_diameter_m": 2.0e-3,
    "spring_preload_n": 4.6,
    "stroke_m": 0.5e-3,
    "discharge_coefficient": 0.8,
}
"""v0's valve parameters where they differ from v1 (both valves; the starting set of
``shared/reference/parameters.md``)."""
V0_CYLINDER = {"spring_rate_n_per_m": 27e3}
"""v0's cylinder parameters where they differ from v1."""


def plant_params(version: str = LATEST_PLANT_VERSION) -> PlantParams:
    """The nominal plant of ``version`` (see :data:`PLANT_VERSIONS`).

    * ``"v1"``: the dataclass defaults; opening-threshold duties fitted to thesis 6.6.1
      (supply 19.5 % / 29.5 %, exhaust 30.5 % / 20.5 % at x = 0 / full stroke).
    * ``"v0"``: the first nominal set (supply 18.0 % / 23.6 %, exhaust 25.2 % / 19.3 %),
      kept bit for bit for the ``-v0`` environment IDs.

    Raises:
        ValueError: unknown version.
    """
    if version not in PLANT_VERSIONS:
        raise ValueError(f"plant version {version!r} is unknown; valid: {list(PLANT_VERSIONS)}")
    v1 = PlantParams()
    if version == "v1":
        return v1
    return v1.replace(
        supply=dataclasses.replace(v1.supply, **V0_VALVE),
        exhaust=dataclasses.replace(v1.exhaust, **V0_VALVE),
        cylinder=dataclasses.replace(v1.cylinder, **V0_CYLINDER),
    )


def nominal() -> PlantParams:
    """The nominal plant of the latest version (all defaults)."""
    return PlantParams()
