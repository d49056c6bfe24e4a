"""The reference solver: a slow solution of the same equations by fixed tiny-step RK4.

(Not to be confused with :mod:`pneumo_env.references`, the reference trajectories a
controller tracks.)

It shares the right-hand side and the mode logic with the fast integrator but
none of its step control: no multirate, no event location, no exact quiet path.
Every mode change is detected at the end of a step of length ``h`` (default
1 µs), so event instants are off by at most ``h``. The tests and the benchmark
compare the fast integrator against it.
"""

import time

import numpy as np
from numba import njit

from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import coil_voltage, project, rk4
from pneumo_env.physics.rhs import determine_modes
from pneumo_env.physics.run import PlantRunner
from pneumo_env.physics.state import rest_state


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
    modes = np.zeros(L.N_MODES, dtype=np.int64)
    steps = 0
    for s in range(3):
        a = edges[s]
        b = edges[s + 1]
        if b - a <= 0.0:
            continue
        on_sup = 0.5 * (a + b) < t_sup
        on_exh = 0.5 * (a + b) < t_exh
        v_sup = coil_voltage(p, L.SUPPLY, on_sup)
        v_exh = coil_voltage(p, L.EXHAUST, on_exh)
        n = int(np.ceil((b - a) / h - 1e-9))
        hh = (b - a) / n
        for _ in range(n):
            determine_modes(y, p, on_sup, on_exh, modes)
            rk4(y, p, v_sup, v_exh, modes, hh, out, k1, k2, k3, k4, tmp)
            y[:] = out
            project(y, p, modes, counts)
            steps += 1
    return steps


def random_duty_sequence(rng: np.random.Generator, n: int) -> np.ndarray:
    """(n, 2) duties that sweep the whole pressure range: signed holds of 1-7 periods,
    20 % idle holds and 15 % holds with both valves driven at once."""
    duties = np.zeros((n, 2))
    k = 0
    while k < n:
        m = int(rng.integers(1, 8))
        u = rng.uniform(-1.0, 1.0)
        r = rng.random()
        if r < 0.2:
            pass
        elif r < 0.35:
            duties[k : k + m] = rng.uniform(0.0, 1.0, 2)
        elif u >= 0.0:
            duties[k : k + m, 0] = u
        else:
            duties[k : k + m, 1] = -u
        k += m
    return duties


def state_ranges(p: np.ndarray, reference_states: np.ndarray) -> np.ndarray:
    """The range each state's error is normalised by.

    Its physical span where it has one (coil currents U/R, plunger lifts x_p,max,
    piston stroke, P_sup − P_atm), else (velocities, gas temperature) the span the
    reference trajectory covered.

    Args:
        p: parameter vector (layout.N_PARAMS).
        reference_states: (n, N_STATE) states of the reference trajectory.
    """
    spans = np.ptp(reference_states, axis=0)
    rng = np.maximum(spans, 1e-12)
    for k in range(L.N_VALVES):
        base = L.VALVE_BLOCK[k]
        rng[L.VALVE_CURRENT[k]] = p[base + L.VP_V_ON] / p[base + L.VP_R_COIL]
        rng[L.VALVE_LIFT[k]] = p[base + L.VP_X_MAX]
        rng[L.VALVE_ARMED[k]] = 1.0
    rng[L.X_CYL] = p[L.PC_X_CYL_MAX]
    rng[L.P_CYL] = p[L.PC_P_SUP] - p[L.PC_P_ATM]
    rng[L.T_GAS] = max(spans[L.T_GAS], 1.0)
    return rng


def compare_to_reference(p: np.ndarray, duties: np.ndarray, h_ref: float = 1e-6) -> dict:
    """Run the fast integrator and the reference side by side from rest over ``duties``.

    Args:
        p: parameter vector (layout.N_PARAMS), e.g. ``PlantParams().to_array()``.
        duties: (n, 2) supply and exhaust duties.
        h_ref: the reference's fixed step [s].

    Returns:
        The per-state maximum error at the period ends normalised by
        :func:`state_ranges`, the opening counts of both, the wall time of each and
        both trajectories.

    Raises:
        PlantError: the fast integrator failed.
    """
    run = PlantRunner(p)
    y = rest_state(p)
    yr = y.copy()
    c_ref = np.zeros(2, dtype=np.int64)
    c_fast = np.zeros(2, dtype=np.int64)
    fast, ref = [y.copy()], [yr.copy()]
    # warm-up on copies, so that loading the compiled kernels is not timed
    run.step(y.copy(), 0.5, 0.0)
    reference_period(yr.copy(), p, 0.5, 0.0, 1e-4, c_ref.copy())
    t_fast = t_ref = 0.0
    for k, (ds, de) in enumerate(np.asarray(duties, dtype=float)):
        t0 = time.perf_counter()
        run.step(y, ds, de, k * run.period_s)
        t1 = time.perf_counter()
        reference_period(yr, p, ds, de, h_ref, c_ref)
        t2 = time.perf_counter()
        c_fast += run.openings
        t_fast += t1 - t0
        t_ref += t2 - t1
        fast.append(y.copy())
        ref.append(yr.copy())
    fast_arr, ref_arr = np.array(fast), np.array(ref)
    err = np.abs(fast_arr - ref_arr).max(axis=0) / state_ranges(p, ref_arr)
    return {
        "error": err,
        "openings_fast": c_fast,
        "openings_ref": c_ref,
        "seconds_fast": t_fast,
        "seconds_ref": t_ref,
        "states_fast": fast_arr,
        "states_ref": ref_arr,
    }
