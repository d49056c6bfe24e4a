"""The complete 9-state model (2.28)-(2.31) as one right-hand side, plus its hybrid modes.

The end stops of the plungers and the piston and the stick phase of (2.24) are
*modes* fixed for the length of one substep (the standard way to integrate a
hybrid system with a fixed-step method): a pinned plunger or a held piston has
zero velocity and zero acceleration, and the integrator locates the instant a
mode ends. Modes are derived from the state itself (a pinned plunger sits
exactly on its stop with exactly zero velocity), so the state vector carries no
hidden flags besides the opening-count hysteresis.
"""

from numba import njit

from pneumo_env.physics import layout as L
from pneumo_env.physics.cylinder import (
    external_force,
    piston_acceleration,
    piston_held,
    pressure_rate_isothermal,
    pressure_temperature_rates,
)
from pneumo_env.physics.valve import coil_current_rate, orifice_mass_flow, plunger_net_force


@njit(cache=True, error_model="numpy")
def port_pressure_difference(y, p, k):
    """P_u − P_d across valve k as the thesis labels its ports: (2.28d) and (2.29d)."""
    if k == L.SUPPLY:
        return p[L.PC_P_SUP] - y[L.P_CYL]
    return y[L.P_CYL] - p[L.PC_P_ATM]


@njit(cache=True, error_model="numpy")
def valve_mode(y, p, k):
    """SEATED / OPEN if valve k's plunger rests on a stop that holds it, else FLYING."""
    base = L.VALVE_BLOCK[k]
    i = y[L.VALVE_CURRENT[k]]
    x = y[L.VALVE_LIFT[k]]
    if y[L.VALVE_VELOCITY[k]] != 0.0:
        return L.FLYING
    dp = port_pressure_difference(y, p, k)
    if x <= 0.0:
        if plunger_net_force(p, base, i, 0.0, 0.0, dp) <= 0.0:
            return L.SEATED
    elif x >= p[base + L.VP_X_MAX]:
        if plunger_net_force(p, base, i, x, 0.0, dp) >= 0.0:
            return L.OPEN
    return L.FLYING


@njit(cache=True, error_model="numpy")
def piston_direction(y, p):
    """Sign of the piston's motion: of v, or of F_e for a piston breaking away from rest."""
    v = y[L.V_CYL]
    if v > 0.0:
        return 1
    if v < 0.0:
        return -1
    return 1 if external_force(p, y[L.X_CYL], y[L.P_CYL]) > 0.0 else -1


@njit(cache=True, error_model="numpy")
def coil_blocked(y, p, k, on):
    """1 while valve k's coil current is held at zero by a diode or clamp in the off-phase."""
    blocks = p[L.VALVE_BLOCK[k] + L.VP_OFF_BLOCKS] > 0.5
    at_zero = y[L.VALVE_CURRENT[k]] <= 0.0
    return 1 if ((not on) & blocks & at_zero) else 0


@njit(cache=True, error_model="numpy")
def determine_modes(y, p, on_sup, on_exh, modes):
    """Fill ``modes`` for the state ``y`` and the PWM phase of each valve."""
    modes[L.M_SUP] = valve_mode(y, p, L.SUPPLY)
    modes[L.M_EXH] = valve_mode(y, p, L.EXHAUST)
    modes[L.M_BLOCK_SUP] = coil_blocked(y, p, L.SUPPLY, on_sup)
    modes[L.M_BLOCK_EXH] = coil_blocked(y, p, L.EXHAUST, on_exh)
    held = False
    if y[L.V_CYL] == 0.0:
        held = piston_held(p, y[L.X_CYL], external_force(p, y[L.X_CYL], y[L.P_CYL]))
    modes[L.M_PISTON_HELD] = 1 if held else 0
    modes[L.M_PISTON_DIR] = piston_direction(y, p)
    modes[L.M_BAND] = 1 if (not held and abs(y[L.V_CYL]) < p[L.PC_DV_KARNOPP]) else 0


@njit(cache=True, error_model="numpy")
def _valve_rates(y, p, k, volt, mode, blocked, dy):
    """(2.31a)-(2.31c) for the supply valve (k = 0), (2.31d)-(2.31f) for the exhaust (k = 1)."""
    base = L.VALVE_BLOCK[k]
    i_slot = L.VALVE_CURRENT[k]
    x_slot = L.VALVE_LIFT[k]
    v_slot = L.VALVE_VELOCITY[k]
    i = y[i_slot]
    x = y[x_slot]
    v = y[v_slot]
    dy[i_slot] = coil_current_rate(p, base, volt, i, x, v, blocked)
    if mode == L.FLYING:
        dp = port_pressure_difference(y, p, k)
        dy[x_slot] = v
        dy[v_slot] = plunger_net_force(p, base, i, x, v, dp) / p[base + L.VP_MASS]
    else:
        dy[x_slot] = 0.0
        dy[v_slot] = 0.0


@njit(cache=True, error_model="numpy")
def rhs(y, p, volt_sup, volt_exh, modes, dy):
    """ẏ for the whole plant, (2.31a)-(2.31i), written into ``dy``."""
    _valve_rates(y, p, L.SUPPLY, volt_sup, modes[L.M_SUP], modes[L.M_BLOCK_SUP] == 1, dy)
    _valve_rates(y, p, L.EXHAUST, volt_exh, modes[L.M_EXH], modes[L.M_BLOCK_EXH] == 1, dy)
    x = y[L.X_CYL]
    v = y[L.V_CYL]
    pc = y[L.P_CYL]
    held = modes[L.M_PISTON_HELD] == 1
    dy[L.X_CYL] = 0.0 if held else v  # (2.31g)
    direction = modes[L.M_PISTON_DIR]
    dy[L.V_CYL] = piston_acceleration(p, x, v, pc, held, direction, modes[L.M_BAND] == 1)
    t_gas = y[L.T_GAS]
    t_air = p[L.PC_T_AIR]
    # (2.28f), (2.29f): supply flow into, exhaust flow out of the cylinder.
    m_sup = orifice_mass_flow(p, L.SUPPLY_BLOCK, y[L.X_SUP], p[L.PC_P_SUP], pc, t_air, t_gas)
    m_exh = orifice_mass_flow(p, L.EXHAUST_BLOCK, y[L.X_EXH], pc, p[L.PC_P_ATM], t_gas, t_air)
    m_net = m_sup - m_exh  # (2.30c)
    if p[L.PC_THERMAL] > 0.5:
        h_sup = m_sup * (t_air if m_sup > 0.0 else t_gas)
        h_exh = m_exh * (t_gas if m_exh > 0.0 else t_air)
        dp_, dt_ = pressure_temperature_rates(p, x, dy[L.X_CYL], pc, t_gas, h_sup - h_exh, m_net)
        dy[L.P_CYL] = dp_
        dy[L.T_GAS] = dt_
    else:
        dy[L.P_CYL] = pressure_rate_isothermal(p, x, dy[L.X_CYL], pc, m_net)  # (2.31i)
        dy[L.T_GAS] = 0.0
    dy[L.ARMED_SUP] = 0.0
    dy[L.ARMED_EXH] = 0.0
