"""A slow reference solution of the same equations: fixed tiny-step RK4, no event location.

It shares the right-hand side and the mode logic with the fast integrator but
none of its step control: no multirate, no event location, no exact quiet path.
Every mode change is detected at the end of a step of length ``h`` (default
1 µs), so event instants are off by at most ``h``. The tests and the benchmark
compare the fast integrator against it.
"""

import numpy as np
from numba import njit

from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import project, rk4
from pneumo_env.physics.rhs import N_MODES, determine_modes


@njit(cache=True, error_model="numpy")
def reference_period(y, p, duty_sup, duty_exh, h, counts):
    """Advance ``y`` one PWM period with fixed RK4 steps of at most ``h``; returns steps taken."""
    period = p[L.PC_PERIOD]
    t_sup = duty_sup * period
    t_exh = duty_exh * period
    edges = np.array([0.0, min(t_sup, t_exh), max(t_sup, t_exh), period])
    k1 = np.empty(L.N_STATE)
    k2 = np.empty(L.N_STATE)
    k3 = np.empty(L.N_STATE)
    k4 = np.empty(L.N_STATE)
    tmp = np.empty(L.N_STATE)
    out = np.empty(L.N_STATE)
    modes = np.zeros(N_MODES, dtype=np.int64)
    steps = 0
    for s in range(3):
        a = edges[s]
        b = edges[s + 1]
        if b - a <= 0.0:
            continue
        on_sup = 0.5 * (a + b) < t_sup
        on_exh = 0.5 * (a + b) < t_exh
        v_sup = p[L.VP_V_ON] if on_sup else p[L.VP_V_OFF]
        v_exh = p[L.NV + L.VP_V_ON] if on_exh else p[L.NV + L.VP_V_OFF]
        n = int(np.ceil((b - a) / h - 1e-9))
        hh = (b - a) / n
        for _ in range(n):
            determine_modes(y, p, on_sup, on_exh, modes)
            rk4(y, p, v_sup, v_exh, modes, hh, out, k1, k2, k3, k4, tmp)
            y[:] = out
            project(y, p, modes, counts)
            steps += 1
    return steps
