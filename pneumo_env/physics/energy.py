"""Energy bookkeeping of the two valves: a diagnostic of the coil models, not used by the env.

:func:`audit_period` advances the plant one PWM period like the fast integrator
(same right-hand side, modes, located events and projections, but a fixed small step
and no quiet path) and integrates, per valve, the power flows of the coil and the
plunger with Simpson's rule on every substep (layout.EN_* columns). Two balances
follow, over any stretch of time:

* circuit:    ∫u·i = Δ(½·L(x_p)·i²) + ∫F_M·ẋ_p + ∫R·i² (+ EN_CLAMP);
* mechanics:  ∫F_M·ẋ_p + ∫F_prs·ẋ_p = Δ(½·m_p·ẋ_p²) + Δ(½·k_p·x_p² + F_pld·x_p)
  + ∫b_p·ẋ_p² + EN_IMPACT.

The mechanical balance is (2.15) times ẋ_p and holds in both coil models. The circuit
balance is (2.6) times i; it holds only for ``coil_model="energy_consistent"``: the
thesis's (2.7)-(2.8) drop i·dL/dt and take the force (2.13) from another law, so the
magnet's work is not drawn from the circuit.
"""

import numpy as np
from numba import njit

from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import coil_voltage, event_step, guards, project, rk4
from pneumo_env.physics.rhs import determine_modes, port_pressure_difference
from pneumo_env.physics.valve import inductance, magnetic_force


@njit(cache=True, error_model="numpy")
def magnetic_energy(p, k, y):
    """½·L(x_p)·i² of valve k's coil [J] (the stored field energy of a linear magnet)."""
    base = L.VALVE_BLOCK[k]
    i = y[L.VALVE_CURRENT[k]]
    return 0.5 * inductance(p, base, y[L.VALVE_LIFT[k]]) * i * i


@njit(cache=True, error_model="numpy")
def plunger_energy(p, k, y):
    """½·m_p·ẋ_p² + ½·k_p·x_p² + F_pld·x_p of valve k's plunger [J], from (2.15)."""
    base = L.VALVE_BLOCK[k]
    x = y[L.VALVE_LIFT[k]]
    v = y[L.VALVE_VELOCITY[k]]
    kinetic = 0.5 * p[base + L.VP_MASS] * v * v
    return kinetic + 0.5 * p[base + L.VP_K_SPRING] * x * x + p[base + L.VP_F_PRELOAD] * x


@njit(cache=True, error_model="numpy")
def _powers(p, k, y, volt, out):
    """The power flows of valve k at state y [W], into ``out`` (layout.EN_* order)."""
    base = L.VALVE_BLOCK[k]
    i = y[L.VALVE_CURRENT[k]]
    x = y[L.VALVE_LIFT[k]]
    v = y[L.VALVE_VELOCITY[k]]
    out[L.EN_ELECTRIC] = volt * i
    out[L.EN_RESISTIVE] = p[base + L.VP_R_COIL] * i * i
    out[L.EN_MAGNET] = magnetic_force(p, base, i, x) * v
    out[L.EN_PRESSURE] = p[base + L.VP_A_ORIFICE] * port_pressure_difference(y, p, k) * v
    out[L.EN_DAMPING] = p[base + L.VP_DAMPING] * v * v


@njit(cache=True, error_model="numpy")
def _accumulate(p, h, y0, ym, y1, volts, acc, q0, qm, q1):
    """Simpson's rule over one substep of length h for both valves."""
    for k in range(L.N_VALVES):
        _powers(p, k, y0, volts[k], q0)
        _powers(p, k, ym, volts[k], qm)
        _powers(p, k, y1, volts[k], q1)
        for j in range(L.EN_DAMPING + 1):
            acc[k, j] += h / 6.0 * (q0[j] + 4.0 * qm[j] + q1[j])


@njit(cache=True, error_model="numpy")
def audit_period(y, p, duty_sup, duty_exh, h, acc, counts):
    """Advance ``y`` one PWM period with substeps of at most ``h``, adding energies to ``acc``.

    Args:
        y: state vector (layout.N_STATE), updated in place.
        p: parameter vector (layout.N_PARAMS).
        duty_sup, duty_exh: duties in [0, 1].
        h: largest substep [s] (1 µs makes the quadrature error negligible).
        acc: (N_VALVES, N_ENERGY) accumulator [J], added to.
        counts: int64[2], incremented by the openings.

    Returns:
        Substeps taken.
    """
    period = p[L.PC_PERIOD]
    t_sup = duty_sup * period
    t_exh = duty_exh * period
    edges = np.array([0.0, min(t_sup, t_exh), max(t_sup, t_exh), period])
    n = L.N_STATE
    ws = (np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n))
    out = np.empty(n)
    mid = np.empty(n)
    modes = np.zeros(L.N_MODES, dtype=np.int64)
    g0 = np.empty(L.N_GUARDS)
    g1 = np.empty(L.N_GUARDS)
    q0 = np.empty(L.N_ENERGY)
    qm = np.empty(L.N_ENERGY)
    q1 = np.empty(L.N_ENERGY)
    volts = np.empty(L.N_VALVES)
    steps = 0
    for s in range(3):
        a = edges[s]
        b = edges[s + 1]
        if b - a <= 0.0:
            continue
        on_sup = 0.5 * (a + b) < t_sup
        on_exh = 0.5 * (a + b) < t_exh
        volts[0] = coil_voltage(p, L.SUPPLY, on_sup)
        volts[1] = coil_voltage(p, L.EXHAUST, on_exh)
        t = a
        while b - t > 1e-13:
            determine_modes(y, p, on_sup, on_exh, modes)
            hh = min(h, b - t)
            guards(y, p, on_sup, on_exh, modes, g0)
            taken = event_step(y, p, on_sup, on_exh, volts[0], volts[1], modes, hh, out, ws, g0, g1)
            k1, k2, k3, k4, tmp, _ = ws
            rk4(y, p, volts[0], volts[1], modes, 0.5 * taken, mid, k1, k2, k3, k4, tmp)
            _accumulate(p, taken, y, mid, out, volts, acc, q0, qm, q1)
            for m in range(n):
                y[m] = out[m]
            before_mech = (plunger_energy(p, 0, y), plunger_energy(p, 1, y))
            before_mag = (magnetic_energy(p, 0, y), magnetic_energy(p, 1, y))
            project(y, p, modes, counts)
            acc[0, L.EN_IMPACT] += before_mech[0] - plunger_energy(p, 0, y)
            acc[1, L.EN_IMPACT] += before_mech[1] - plunger_energy(p, 1, y)
            acc[0, L.EN_CLAMP] += before_mag[0] - magnetic_energy(p, 0, y)
            acc[1, L.EN_CLAMP] += before_mag[1] - magnetic_energy(p, 1, y)
            t = b if taken >= b - t else t + taken
            steps += 1
    return steps
