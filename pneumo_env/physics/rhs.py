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

# Plunger modes.
FLYING = 0
SEATED = 1
OPEN = 2
# Indices into the integer mode vector.
M_SUP = 0
M_EXH = 1
M_PISTON_HELD = 2
M_BLOCK_SUP = 3
M_BLOCK_EXH = 4
M_PISTON_DIR = 5  # ±1, sign of piston motion frozen for a substep
M_BAND = 6  # 1 while a sliding piston is inside the Karnopp band |v| < Δv
N_MODES = 7


@njit(cache=True, error_model="numpy")
def port_pressure_difference(y, p, k):
    """P_u − P_d across valve k as the thesis labels its ports: (2.28d) and (2.29d)."""
    if k == 0:
        return p[L.PC_P_SUP] - y[L.P_CYL]
    return y[L.P_CYL] - p[L.PC_P_ATM]


@njit(cache=True, error_model="numpy")
def valve_mode(y, p, k):
    """SEATED / OPEN if valve k's plunger rests on a stop that holds it, else FLYING."""
    base = k * L.NV
    off = k * 3
    x = y[off + 1]
    if y[off + 2] != 0.0:
        return FLYING
    dp = port_pressure_difference(y, p, k)
    if x <= 0.0:
        if plunger_net_force(p, base, y[off], 0.0, 0.0, dp) <= 0.0:
            return SEATED
    elif x >= p[base + L.VP_X_MAX]:
        if plunger_net_force(p, base, y[off], x, 0.0, dp) >= 0.0:
            return OPEN
    return FLYING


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
def determine_modes(y, p, on_sup, on_exh, modes):
    """Fill ``modes`` for the state ``y`` and the PWM phase of each valve."""
    modes[M_SUP] = valve_mode(y, p, 0)
    modes[M_EXH] = valve_mode(y, p, 1)
    held = False
    if y[L.V_CYL] == 0.0:
        held = piston_held(p, y[L.X_CYL], external_force(p, y[L.X_CYL], y[L.P_CYL]))
    modes[M_PISTON_HELD] = 1 if held else 0
    modes[M_PISTON_DIR] = piston_direction(y, p)
    modes[M_BAND] = 1 if (not held and abs(y[L.V_CYL]) < p[L.PC_DV_KARNOPP]) else 0
    modes[M_BLOCK_SUP] = 1 if (not on_sup and p[L.VP_OFF_BLOCKS] > 0.5 and y[L.I_SUP] <= 0.0) else 0
    blocks_exh = p[L.NV + L.VP_OFF_BLOCKS] > 0.5
    modes[M_BLOCK_EXH] = 1 if (not on_exh and blocks_exh and y[L.I_EXH] <= 0.0) else 0


@njit(cache=True, error_model="numpy")
def _valve_rates(y, p, k, volt, mode, blocked, dy):
    """(2.31a)-(2.31c) for the supply valve (k = 0), (2.31d)-(2.31f) for the exhaust (k = 1)."""
    base = k * L.NV
    off = k * 3
    i = y[off]
    x = y[off + 1]
    v = y[off + 2]
    dy[off] = coil_current_rate(p, base, volt, i, x, blocked)
    if mode == FLYING:
        dp = port_pressure_difference(y, p, k)
        dy[off + 1] = v
        dy[off + 2] = plunger_net_force(p, base, i, x, v, dp) / p[base + L.VP_MASS]
    else:
        dy[off + 1] = 0.0
        dy[off + 2] = 0.0


@njit(cache=True, error_model="numpy")
def rhs(y, p, volt_sup, volt_exh, modes, dy):
    """ẏ for the whole plant, (2.31a)-(2.31i), written into ``dy``."""
    _valve_rates(y, p, 0, volt_sup, modes[M_SUP], modes[M_BLOCK_SUP] == 1, dy)
    _valve_rates(y, p, 1, volt_exh, modes[M_EXH], modes[M_BLOCK_EXH] == 1, dy)
    x = y[L.X_CYL]
    v = y[L.V_CYL]
    pc = y[L.P_CYL]
    held = modes[M_PISTON_HELD] == 1
    dy[L.X_CYL] = 0.0 if held else v  # (2.31g)
    dy[L.V_CYL] = piston_acceleration(p, x, v, pc, held, modes[M_PISTON_DIR], modes[M_BAND] == 1)
    t_gas = y[L.T_GAS]
    t_air = p[L.PC_T_AIR]
    # (2.28f), (2.29f): supply flow into, exhaust flow out of the cylinder.
    m_sup = orifice_mass_flow(p, 0, y[L.X_SUP], p[L.PC_P_SUP], pc, t_air, t_gas)
    m_exh = orifice_mass_flow(p, L.NV, y[L.X_EXH], pc, p[L.PC_P_ATM], t_gas, t_air)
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
