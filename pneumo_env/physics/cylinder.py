"""The spring-return cylinder: piston with stick-slip friction and the gas volume (thesis 2.4)."""

from numba import njit

from pneumo_env.physics import layout as L


@njit(cache=True, error_model="numpy")
def external_force(p, x, pressure):
    """F_e of (2.24): every force on the piston but friction, from (2.23) [N]."""
    return (pressure - p[L.PC_P_ATM]) * p[L.PC_A_CYL] - p[L.PC_K_CYL] * x - p[L.PC_F_CYL_PRELOAD]


@njit(cache=True, error_model="numpy")
def piston_held(p, x, f_ext):
    """True if a piston at rest stays at rest: static friction (2.24) or an end stop holds it.

    Inside the stroke it sticks while |F_e| ≤ F_s. At x = 0 the stop takes any
    inward force, so it stays while F_e ≤ F_s; at full stroke while F_e ≥ −F_s.
    """
    f_s = p[L.PC_F_STATIC]
    if x <= 0.0:
        return f_ext <= f_s
    if x >= p[L.PC_X_CYL_MAX]:
        return f_ext >= -f_s
    return abs(f_ext) <= f_s


@njit(cache=True, error_model="numpy")
def friction_force(p, v, direction, in_band):
    """F_friction of (2.24) for a sliding piston [N].

    ``direction`` (±1) is the sign of motion and ``in_band`` whether |v| < Δv,
    both frozen for a substep: inside the Karnopp band the friction is
    F_s·direction, outside it F(v) = F_c·sgn(v) + b·v (Coulomb plus viscous; the
    thesis's F(v) is viscous only, the Coulomb term F_c is an addition).
    ``direction`` is sgn(v) for a moving piston and sgn(F_e) for one breaking away
    from rest (:func:`pneumo_env.physics.rhs.piston_direction`), so inside the band
    the thesis's F_s·sgn(F_e) holds at break-away; a piston *moving* against F_e
    gets F_s·sgn(v) instead, a deliberate departure that keeps friction dissipative
    (docs/model.md). Freezing both keeps the right-hand side smooth inside a
    substep, so a velocity reversal or the exit from the band is a located event
    instead of a jump inside an RK4 step. The thesis's second branch (|F_e| < F_s
    inside the band, friction = F_e) is the held mode of :func:`piston_held`: an
    exact stick with v = 0.
    """
    if in_band:
        return p[L.PC_F_STATIC] * direction
    return p[L.PC_F_COULOMB] * direction + p[L.PC_B_VISCOUS] * v


@njit(cache=True, error_model="numpy")
def piston_acceleration(p, x, v, pressure, held, direction, in_band):
    """ẍ_cyl of (2.23) = (2.31h); zero while static friction or a stop holds the piston."""
    if held:
        return 0.0
    f_ext = external_force(p, x, pressure)
    return (f_ext - friction_force(p, v, direction, in_band)) / p[L.PC_M_PISTON]  # (2.23)


@njit(cache=True, error_model="numpy")
def gas_volume(p, x):
    """V = V_d + A_cyl·x_cyl, the volume under (2.27) [m³]."""
    return p[L.PC_V_DEAD] + p[L.PC_A_CYL] * x


@njit(cache=True, error_model="numpy")
def pressure_rate_isothermal(p, x, v, pressure, mdot_net):
    """Ṗ_cyl of (2.27) = (2.30b): (R·T_air·ṁ − ẋ·A_cyl·P) / (V_d + x·A_cyl)."""
    r_t = p[L.PC_R_GAS] * p[L.PC_T_AIR]
    return (r_t * mdot_net - v * p[L.PC_A_CYL] * pressure) / gas_volume(p, x)


@njit(cache=True, error_model="numpy")
def pressure_temperature_rates(p, x, v, pressure, temp, enthalpy_in, mdot_net):
    """(Ṗ, Ṫ) of the gas with energy balance and wall heat exchange (section 5.3).

    A departure from the isothermal (2.25)-(2.27), which the thesis names as the
    cause of Figure 5.5 but leaves out. First law for the open volume, ideal gas:
    Ṗ = [γ·R·Σṁ_k·T_k + (γ−1)·Q̇ − γ·P·V̇] / V, with Q̇ = hA·(T_wall − T);
    Ṫ = T·(Ṗ/P + V̇/V − ṁ/m), m = P·V/(R·T).

    Args:
        enthalpy_in: Σ ṁ_k·T_k over the ports, signed (inflow at its upstream
            temperature, outflow at the gas temperature) [kg·K/s].
        mdot_net: Σ ṁ_k, net mass inflow [kg/s].
    """
    r = p[L.PC_R_GAS]
    gamma = p[L.PC_GAMMA]
    vol = gas_volume(p, x)
    vol_rate = p[L.PC_A_CYL] * v
    q_wall = p[L.PC_HEAT_CONDUCTANCE] * (p[L.PC_T_AIR] - temp)
    p_rate = (gamma * r * enthalpy_in + (gamma - 1.0) * q_wall - gamma * pressure * vol_rate) / vol
    mass = pressure * vol / (r * temp)
    t_rate = temp * (p_rate / pressure + vol_rate / vol - mdot_net / mass)
    return p_rate, t_rate
