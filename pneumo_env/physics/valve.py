"""The 2/2 on/off solenoid valve: coil, electromagnet, plunger and orifice (thesis 2.3).

Pure numba kernels over the flat parameter vector ``p``; ``base`` is the offset
of the valve's block, ``layout.VALVE_BLOCK[k]`` (``SUPPLY_BLOCK`` or ``EXHAUST_BLOCK``).
"""

import math

from numba import njit

from pneumo_env.physics import layout as L


@njit(cache=True, error_model="numpy")
def coil_current_rate(p, base, volt, i, x, v, blocked):
    """di/dt of the RL coil: (2.8) = (2.31a)/(2.31d), or the full (2.6).

    ``coil_model="thesis"`` (VP_COIL_MODEL = 0): L = L_0 + α_L·x_p (2.7) and the
    term i·dL/dt of (2.6) neglected, as the thesis does (2.8). ``"energy_consistent"``
    (VP_COIL_MODEL = 1): L(x_p) = L_leak + 2K/(x_0 − x_p), with 2K = μ0·N²·A_p the
    gap inductance of (2.4) with (2.12), and the full (2.6):
    di/dt = (u − R·i − i·(dL/dx_p)·ẋ_p)/L(x_p), dL/dx_p = 2K/(x_0 − x_p)².

    ``blocked`` is set while a free-wheel diode or an output clamp has brought the
    current to zero in the off-phase: a diode conducts one way only, so the current
    stays at zero (a departure from the thesis's 0 V off-phase, section 5.7).
    """
    if blocked:
        return 0.0
    r = p[base + L.VP_R_COIL]
    if p[base + L.VP_COIL_MODEL] > 0.5:
        gap = p[base + L.VP_X0] - x
        two_k = 2.0 * p[base + L.VP_K_MAG]
        inductance = p[base + L.VP_L_LEAK] + two_k / gap
        back_emf = i * (two_k / (gap * gap)) * v  # i·(dL/dx_p)·ẋ_p of (2.6)
        return (volt - r * i - back_emf) / inductance
    inductance = p[base + L.VP_L0] + p[base + L.VP_ALPHA_L] * x  # (2.7)
    return (volt - r * i) / inductance


@njit(cache=True, error_model="numpy")
def inductance(p, base, x):
    """L(x_p) [H] of the valve's coil model: (2.7), or L_leak + 2K/(x_0 − x_p)."""
    if p[base + L.VP_COIL_MODEL] > 0.5:
        return p[base + L.VP_L_LEAK] + 2.0 * p[base + L.VP_K_MAG] / (p[base + L.VP_X0] - x)
    return p[base + L.VP_L0] + p[base + L.VP_ALPHA_L] * x


@njit(cache=True, error_model="numpy")
def magnetic_force(p, base, i, x):
    """F_M = μ0·A_p·N²·i² / (2(x_0 − x_p)²), (2.13) with B of (2.12).

    The same law in both coil models: it is ½·i²·dL/dx_p of the energy-consistent
    inductance L_leak + μ0·N²·A_p/(x_0 − x_p) (the co-energy force).
    """
    gap = p[base + L.VP_X0] - x
    return p[base + L.VP_K_MAG] * i * i / (gap * gap)


@njit(cache=True, error_model="numpy")
def plunger_net_force(p, base, i, x, v, dp_port):
    """Right-hand side of (2.15): F_M + F_prs − F_pld − k_p·x_p − b_p·ẋ_p.

    ``dp_port`` is P_u − P_d across the valve's ports as the thesis labels them
    (supply: P_sup − P_cyl (2.28d); exhaust: P_cyl − P_atm (2.29d)); the
    pressure force (2.14) acts on the orifice area in the opening direction.
    """
    f_prs = p[base + L.VP_A_ORIFICE] * dp_port  # (2.14)
    return (
        magnetic_force(p, base, i, x)
        + f_prs
        - p[base + L.VP_F_PRELOAD]
        - p[base + L.VP_K_SPRING] * x
        - p[base + L.VP_DAMPING] * v
    )


@njit(cache=True, error_model="numpy")
def psi(p, pr):
    """Ψ(P_r) of (2.20), linear above P_r = PC_PSI_LIN so that Ψ(1) = 0 (2.21)-(2.22).

    The linear piece joins Ψ continuously at the switch point and reaches zero
    at P_r = 1, which removes the infinite slope of (2.22) (Figure 2.11).
    """
    if pr <= p[L.PC_PR_CRIT]:
        return p[L.PC_PSI_CHOKED]
    pr_lin = p[L.PC_PSI_LIN]
    if pr >= pr_lin:
        if pr >= 1.0:
            return 0.0
        return p[L.PC_PSI_AT_LIN] * (1.0 - pr) / (1.0 - pr_lin)
    # P_r^(2/γ) − P_r^((γ+1)/γ) via one log and two exp (cheaper than two pow).
    log_pr = math.log(pr)
    val = math.exp(p[L.PC_EXP_A] * log_pr) - math.exp(p[L.PC_EXP_B] * log_pr)
    return math.sqrt(p[L.PC_PSI_COEF] * val)


@njit(cache=True, error_model="numpy")
def orifice_mass_flow(p, base, x, p_a, p_b, t_a, t_b):
    """Signed mass flow from port a to port b, (2.16)-(2.19) [kg/s].

    A_v = π·d_o·x_p (2.16); ṁ = C_d·A_v·P_u/√(R·T_u)·Ψ(P_d/P_u) (2.19). The
    thesis writes each valve for one flow direction (2.28f, 2.29f); here the
    upstream side is whichever port has the higher pressure, and the upstream
    gas temperature is used, so reverse flow is handled by the same law.
    """
    if x <= 0.0:
        return 0.0
    area = p[base + L.VP_CIRCUMFERENCE] * x  # (2.16)
    cd = p[base + L.VP_CD]
    r = p[L.PC_R_GAS]
    if p_a >= p_b:
        return cd * area * p_a / math.sqrt(r * t_a) * psi(p, p_b / p_a)
    return -cd * area * p_b / math.sqrt(r * t_b) * psi(p, p_a / p_b)
