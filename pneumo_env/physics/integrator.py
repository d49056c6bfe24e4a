"""Advance the plant one PWM period: hybrid RK4 with located events and an exact quiet path.

How a period is integrated
--------------------------
* The period is cut at the two PWM switching instants u_sup·T and u_exh·T, so the
  coil voltages are constant inside every segment and no substep straddles an edge.
* Inside a segment, classical RK4 runs with a step chosen by mode: ``fine`` while
  a plunger is in flight, ``piston`` while the piston slides, ``coarse`` while
  only the coil currents and the pressure move (multirate by mode).
* Mode changes are *events* located inside the substep by regula falsi (Illinois)
  on a guard function: plunger lift-off and release (net force through zero),
  plunger impact on a stop, piston break-away (|F_e| through F_s), piston stop
  or reversal (velocity through zero), the piston leaving the Karnopp band
  |v| < Δv (where friction steps from F_s to F(v)), piston impact on a stop, the coil
  current reaching zero behind a diode or clamp, and an armed plunger crossing its
  open threshold (so that the opening count never misses a short lift). The step is
  cut at the event.
* Impacts are plastic: the plunger or piston stops on the stop (no bounce).
* Exact quiet path: while both plungers are seated and the piston is held
  (isothermal model), nothing moves but the two coil currents, whose solution
  i(t) = V/R + (i0 − V/R)·exp(−t·R/L) is exact; the lift-off instant follows in
  closed form. Such stretches cost one ``exp`` and one ``log`` per valve.

Openings
--------
An opening of a valve is counted when its plunger, having rested on its seat
(x_p = 0) since the previous counted opening, rises above the open threshold
(a fraction of the plunger stroke, default 5 %). The armed flag in the state is
the hysteresis: a plunger that lifts, falls back and lifts again without
re-seating counts once, and a lift that never reaches the threshold counts zero.
"""

import math

import numpy as np
from numba import njit

from pneumo_env.physics import layout as L
from pneumo_env.physics.borrow import borrowed
from pneumo_env.physics.cylinder import external_force
from pneumo_env.physics.rhs import (
    FLYING,
    M_BAND,
    M_BLOCK_EXH,
    M_BLOCK_SUP,
    M_EXH,
    M_PISTON_DIR,
    M_PISTON_HELD,
    M_SUP,
    N_MODES,
    SEATED,
    determine_modes,
    port_pressure_difference,
    rhs,
)
from pneumo_env.physics.valve import plunger_net_force

N_GUARDS = 12
INACTIVE = 1e300
N_TRACE_COLS = 1 + L.N_STATE + 2  # t, state, coil voltages
EVENT_TIME_TOL = 1e-8  # s, bracket width at which event location stops
MAX_EVENT_ITER = 8
MAX_SUBSTEPS = 200_000  # per period; guards against a Zeno loop

STATUS_OK = 0
STATUS_NONFINITE = 1
STATUS_TOO_MANY_STEPS = 2


@njit(cache=True, error_model="numpy")
def rk4(y, p, v_sup, v_exh, modes, h, out, k1, k2, k3, k4, tmp):
    """One classical RK4 step of length h with the modes frozen; result in ``out``."""
    n = y.shape[0]
    rhs(y, p, v_sup, v_exh, modes, k1)
    for j in range(n):
        tmp[j] = y[j] + 0.5 * h * k1[j]
    rhs(tmp, p, v_sup, v_exh, modes, k2)
    for j in range(n):
        tmp[j] = y[j] + 0.5 * h * k2[j]
    rhs(tmp, p, v_sup, v_exh, modes, k3)
    for j in range(n):
        tmp[j] = y[j] + h * k3[j]
    rhs(tmp, p, v_sup, v_exh, modes, k4)
    for j in range(n):
        out[j] = y[j] + h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])


@njit(cache=True, error_model="numpy")
def _valve_guards(y, p, k, mode, g):
    """Guards of valve k in slots 2k, 2k+1: positive while the mode lasts."""
    base = k * L.NV
    off = k * 3
    if mode == FLYING:
        g[2 * k] = y[off + 1]  # seat
        g[2 * k + 1] = p[base + L.VP_X_MAX] - y[off + 1]  # full lift
        # An armed plunger crossing the open threshold: located, so that a short lift
        # peaking between two step ends is still counted.
        armed = y[L.ARMED_SUP + k] > 0.5
        g[10 + k] = p[base + L.VP_OPEN_THRESHOLD] - y[off + 1] if armed else INACTIVE
        return
    g[10 + k] = INACTIVE
    dp = port_pressure_difference(y, p, k)
    f = plunger_net_force(p, base, y[off], y[off + 1], 0.0, dp)
    g[2 * k] = -f if mode == SEATED else f  # lift-off / release
    g[2 * k + 1] = INACTIVE


@njit(cache=True, error_model="numpy")
def guards(y, p, on_sup, on_exh, modes, g):
    """All guard values for the modes frozen at the start of a substep."""
    _valve_guards(y, p, 0, modes[M_SUP], g)
    _valve_guards(y, p, 1, modes[M_EXH], g)
    x = y[L.X_CYL]
    if modes[M_PISTON_HELD] == 1:
        f_ext = external_force(p, x, y[L.P_CYL])
        f_s = p[L.PC_F_STATIC]
        if x <= 0.0:
            g[4] = f_s - f_ext
        elif x >= p[L.PC_X_CYL_MAX]:
            g[4] = f_s + f_ext
        else:
            g[4] = f_s - abs(f_ext)
        g[5] = INACTIVE
        g[6] = INACTIVE
        g[9] = INACTIVE
    else:
        g[4] = x
        g[5] = p[L.PC_X_CYL_MAX] - x
        g[6] = y[L.V_CYL] * modes[M_PISTON_DIR]
        # Leaving the Karnopp band (friction steps from F_s to F_c + b·Δv), located too.
        band = p[L.PC_DV_KARNOPP]
        g[9] = band - abs(y[L.V_CYL]) if modes[M_BAND] == 1 else INACTIVE
    g[7] = (
        y[L.I_SUP]
        if (not on_sup and p[L.VP_OFF_BLOCKS] > 0.5 and modes[M_BLOCK_SUP] == 0)
        else INACTIVE
    )
    blocks_exh = p[L.NV + L.VP_OFF_BLOCKS] > 0.5
    g[8] = y[L.I_EXH] if (not on_exh and blocks_exh and modes[M_BLOCK_EXH] == 0) else INACTIVE


@njit(cache=True, error_model="numpy")
def _earliest_crossing(g0, g1):
    """Index and linear-interpolation fraction of the first guard that went negative."""
    best = -1
    frac = 2.0
    for j in range(N_GUARDS):
        if g1[j] < 0.0 and g0[j] < INACTIVE:
            a = g0[j] if g0[j] > 0.0 else 0.0
            f = a / (a - g1[j])
            if f < frac:
                frac = f
                best = j
    return best, frac


@njit(cache=True, error_model="numpy")
def event_step(y, p, on_sup, on_exh, v_sup, v_exh, modes, h, out, ws, g0, g1):
    """RK4 step of at most h, cut at the first event; returns the length taken.

    The event instant is bracketed and refined by regula falsi with the Illinois
    modification until the bracket is shorter than EVENT_TIME_TOL; the state
    returned in ``out`` lies just past the event (its guard is negative).
    """
    k1, k2, k3, k4, tmp, ytry = ws
    rk4(y, p, v_sup, v_exh, modes, h, out, k1, k2, k3, k4, tmp)
    guards(out, p, on_sup, on_exh, modes, g1)
    j, frac = _earliest_crossing(g0, g1)
    if j < 0:
        return h
    lo, g_lo = 0.0, max(g0[j], 0.0)
    hi, g_hi = h, g1[j]
    side = 0
    for _ in range(MAX_EVENT_ITER):
        if hi - lo < EVENT_TIME_TOL:
            break
        ht = lo + (hi - lo) * g_lo / (g_lo - g_hi)
        if ht <= lo or ht >= hi:
            ht = 0.5 * (lo + hi)
        rk4(y, p, v_sup, v_exh, modes, ht, ytry, k1, k2, k3, k4, tmp)
        guards(ytry, p, on_sup, on_exh, modes, g1)
        gt = g1[j]
        if gt < 0.0:
            hi, g_hi = ht, gt
            for m in range(out.shape[0]):
                out[m] = ytry[m]
            if side == -1:
                g_lo *= 0.5
            side = -1
        else:
            lo, g_lo = ht, gt
            if side == 1:
                g_hi *= 0.5
            side = 1
    return hi  # ``out`` was last written at ``hi``


@njit(cache=True, error_model="numpy")
def _project_valve(y, p, k, mode, counts):
    """Plastic impact on a stop, re-arming on the seat and opening count for valve k."""
    off = k * 3
    x_max = p[k * L.NV + L.VP_X_MAX]
    if mode == FLYING:
        if y[off + 1] < 0.0:
            y[off + 1] = 0.0
            y[off + 2] = 0.0
        elif y[off + 1] > x_max:
            y[off + 1] = x_max
            y[off + 2] = 0.0
    armed = L.ARMED_SUP + k
    if y[off + 1] <= 0.0:
        y[armed] = 1.0
    elif y[armed] > 0.5 and y[off + 1] >= p[k * L.NV + L.VP_OPEN_THRESHOLD]:
        y[armed] = 0.0
        counts[k] += 1


@njit(cache=True, error_model="numpy")
def project(y, p, modes, counts):
    """Apply the mode transitions that the accepted substep ended on."""
    _project_valve(y, p, 0, modes[M_SUP], counts)
    _project_valve(y, p, 1, modes[M_EXH], counts)
    # Current held at zero by the diode / clamp (it cannot reverse).
    if y[L.I_SUP] < 0.0 and p[L.VP_OFF_BLOCKS] > 0.5:
        y[L.I_SUP] = 0.0
    if y[L.I_EXH] < 0.0 and p[L.NV + L.VP_OFF_BLOCKS] > 0.5:
        y[L.I_EXH] = 0.0
    if modes[M_PISTON_HELD] == 1:
        return
    x = y[L.X_CYL]
    x_max = p[L.PC_X_CYL_MAX]
    if x < 0.0:
        y[L.X_CYL] = 0.0
        y[L.V_CYL] = 0.0
    elif x > x_max:
        y[L.X_CYL] = x_max
        y[L.V_CYL] = 0.0
    elif y[L.V_CYL] * modes[M_PISTON_DIR] < 0.0:
        y[L.V_CYL] = 0.0  # velocity through zero: stick or reverse, decided next substep
    elif abs(y[L.V_CYL]) < p[L.PC_DV_KARNOPP]:
        # Karnopp band of (2.24): a slow piston whose |F_e| < F_s sticks.
        if abs(external_force(p, x, y[L.P_CYL])) < p[L.PC_F_STATIC]:
            y[L.V_CYL] = 0.0


@njit(cache=True, error_model="numpy")
def _coil_exact(i0, volt, r, ind, blocks, dt):
    """Exact RL current after dt at constant V and L; a blocking off-phase stops at zero."""
    i_inf = volt / r
    i = i_inf + (i0 - i_inf) * math.exp(-dt * r / ind)
    if blocks and i < 0.0:
        return 0.0
    return i


@njit(cache=True, error_model="numpy")
def _time_to_lift(p, k, y, volt):
    """Closed-form time until the seated plunger of valve k lifts off (inf if never).

    Seated, F_net = K·i²/x_0² + F_prs − F_pld, so lift-off is i = x_0·√((F_pld − F_prs)/K).
    """
    base = k * L.NV
    r = p[base + L.VP_R_COIL]
    ind = p[base + L.VP_L0]
    need = p[base + L.VP_F_PRELOAD] - p[base + L.VP_A_ORIFICE] * port_pressure_difference(y, p, k)
    if need <= 0.0:
        return 0.0
    i_lift = p[base + L.VP_X0] * math.sqrt(need / p[base + L.VP_K_MAG])
    i_inf = volt / r
    i0 = y[k * 3]
    if i0 >= i_lift:
        return 0.0
    if i_inf <= i_lift:
        return math.inf
    return ind / r * math.log((i_inf - i0) / (i_inf - i_lift))


@njit(cache=True, error_model="numpy")
def quiet_advance(y, p, v_sup, v_exh, dt_max):
    """Advance a plant with both plungers seated and the piston held; exact.

    Returns the time advanced: ``dt_max`` or, earlier, the first lift-off instant.
    """
    dt = dt_max
    t_lift_sup = _time_to_lift(p, 0, y, v_sup)
    t_lift_exh = _time_to_lift(p, 1, y, v_exh)
    if t_lift_sup < dt:
        dt = t_lift_sup
    if t_lift_exh < dt:
        dt = t_lift_exh
    y[L.I_SUP] = _coil_exact(
        y[L.I_SUP], v_sup, p[L.VP_R_COIL], p[L.VP_L0], p[L.VP_OFF_BLOCKS] > 0.5, dt
    )
    e = L.NV
    y[L.I_EXH] = _coil_exact(
        y[L.I_EXH], v_exh, p[e + L.VP_R_COIL], p[e + L.VP_L0], p[e + L.VP_OFF_BLOCKS] > 0.5, dt
    )
    return dt


@njit(cache=True, error_model="numpy")
def _is_quiet(y, p, modes):
    if modes[M_SUP] != SEATED or modes[M_EXH] != SEATED or modes[M_PISTON_HELD] != 1:
        return False
    if y[L.X_SUP] != 0.0 or y[L.X_EXH] != 0.0:
        return False
    return p[L.PC_THERMAL] < 0.5 or y[L.T_GAS] == p[L.PC_T_AIR]


@njit(cache=True, error_model="numpy")
def _record(trace, ntrace, t, y, v_sup, v_exh):
    n = ntrace[0]
    if n >= trace.shape[0]:
        return
    trace[n, 0] = t
    for j in range(L.N_STATE):
        trace[n, 1 + j] = y[j]
    trace[n, 1 + L.N_STATE] = v_sup
    trace[n, 2 + L.N_STATE] = v_exh
    ntrace[0] = n + 1


@njit(cache=True, error_model="numpy")
def advance_segment(y, p, t0, t1, on_sup, on_exh, counts, trace, ntrace, ws, out, modes, g0, g1):
    """Advance from t0 to t1 (local period time) with constant coil voltages.

    Returns the number of substeps taken, or −1 if MAX_SUBSTEPS was exceeded.
    """
    v_sup = p[L.VP_V_ON] if on_sup else p[L.VP_V_OFF]
    v_exh = p[L.NV + L.VP_V_ON] if on_exh else p[L.NV + L.VP_V_OFF]
    t = t0
    steps = 0
    allow_quiet = True
    while t1 - t > 1e-13:
        steps += 1
        if steps > MAX_SUBSTEPS:
            return -1
        determine_modes(y, p, on_sup, on_exh, modes)
        if allow_quiet and _is_quiet(y, p, modes):
            dt = quiet_advance(y, p, v_sup, v_exh, t1 - t)
            t = t1 if dt >= t1 - t else t + dt
            allow_quiet = False  # a lift-off is due: take a regular substep next
            _record(trace, ntrace, t, y, v_sup, v_exh)
            continue
        allow_quiet = True
        flying = modes[M_SUP] == FLYING or modes[M_EXH] == FLYING
        if flying:
            h = p[L.PC_H_FINE]
        elif modes[M_PISTON_HELD] == 0:
            h = p[L.PC_H_PISTON]
        else:
            h = p[L.PC_H_COARSE]
        if h > t1 - t:
            h = t1 - t
        guards(y, p, on_sup, on_exh, modes, g0)
        taken = event_step(y, p, on_sup, on_exh, v_sup, v_exh, modes, h, out, ws, g0, g1)
        for m in range(y.shape[0]):
            y[m] = out[m]
        project(y, p, modes, counts)
        t = t1 if taken >= t1 - t else t + taken
        _record(trace, ntrace, t, y, v_sup, v_exh)
    return steps


# Rows of the float workspace of ``step_period_ws``.
WORK_K1 = 0  # RK4 stages k1-k4
WORK_K2 = 1
WORK_K3 = 2
WORK_K4 = 3
WORK_TMP = 4  # RK4 stage state
WORK_TRY = 5  # trial state of the event location
WORK_OUT = 6  # state at the end of the substep taken
WORK_G0 = 7  # guards at the start of the substep
WORK_G1 = 8  # guards at its end
N_WORK_ROWS = 9
N_WORK_COLS = max(L.N_STATE, N_GUARDS)


@njit(cache=True, error_model="numpy")
def new_workspace():
    """A fresh workspace for :func:`step_period_ws`: (float64 work, int64 modes)."""
    return np.empty((N_WORK_ROWS, N_WORK_COLS)), np.zeros(N_MODES, dtype=np.int64)


@njit(cache=True, error_model="numpy")
def step_period(y, p, duty_sup, duty_exh, counts, trace, ntrace):
    """Advance the plant state ``y`` in place by one PWM period.

    Args:
        y: state vector (layout.N_STATE), updated in place.
        p: parameter vector (layout.N_PARAMS).
        duty_sup, duty_exh: duty u of each valve in [0, 1], (2.1)-(2.2).
        counts: int64[2], incremented by the openings of each valve.
        trace: float64[n, N_TRACE_COLS] buffer for substeps (n may be 0).
        ntrace: int64[1], rows of ``trace`` written so far (updated).

    Returns:
        Substeps taken (>= 0), or −STATUS_* on failure.
    """
    work, modes = new_workspace()
    return step_period_ws(y, p, duty_sup, duty_exh, counts, trace, ntrace, work, modes)


@njit(cache=True, error_model="numpy")
def step_period_ws(y, p, duty_sup, duty_exh, counts, trace, ntrace, work, modes):
    """:func:`step_period` with a caller-owned workspace (no allocation).

    The arrays are passed on as borrowed views (:mod:`pneumo_env.physics.borrow`):
    numba then does no atomic reference counting at the call boundaries inside the
    period, which halves the cost of a period. The results are bit for bit those of
    :func:`step_period`.

    Args:
        y, p, duty_sup, duty_exh, counts, trace, ntrace: as :func:`step_period`.
        work: float64[N_WORK_ROWS, N_WORK_COLS] scratch (contents ignored, overwritten).
        modes: int64[N_MODES] scratch (reset to zero here).
        None of the arrays may overlap another.

    Returns:
        Substeps taken (>= 0), or −STATUS_* on failure.

    Raises:
        ValueError: ``work`` or ``modes`` is smaller than the shapes above.
    """
    if work.shape[0] < N_WORK_ROWS or work.shape[1] < N_WORK_COLS or modes.shape[0] < N_MODES:
        raise ValueError("step_period_ws: work must be (N_WORK_ROWS, N_WORK_COLS), modes N_MODES")
    return _step_period(
        borrowed(y),
        borrowed(p),
        duty_sup,
        duty_exh,
        borrowed(counts),
        borrowed(trace),
        borrowed(ntrace),
        borrowed(work),
        borrowed(modes),
    )


@njit(cache=True, error_model="numpy")
def _step_period(y, p, duty_sup, duty_exh, counts, trace, ntrace, work, modes):
    """The period itself: three constant-voltage segments cut at the PWM edges."""
    period = p[L.PC_PERIOD]
    t_sup = duty_sup * period  # (2.28a): high for t <= u·T
    t_exh = duty_exh * period
    edges = (0.0, min(t_sup, t_exh), max(t_sup, t_exh), period)
    ns = L.N_STATE
    ws = (
        work[WORK_K1, :ns],
        work[WORK_K2, :ns],
        work[WORK_K3, :ns],
        work[WORK_K4, :ns],
        work[WORK_TMP, :ns],
        work[WORK_TRY, :ns],
    )
    out = work[WORK_OUT, :ns]
    g0 = work[WORK_G0, :N_GUARDS]
    g1 = work[WORK_G1, :N_GUARDS]
    modes[:] = 0
    total = 0
    _record(
        trace,
        ntrace,
        0.0,
        y,
        p[L.VP_V_ON] if t_sup > 0.0 else p[L.VP_V_OFF],
        p[L.NV + L.VP_V_ON] if t_exh > 0.0 else p[L.NV + L.VP_V_OFF],
    )
    for s in range(3):
        a = edges[s]
        b = edges[s + 1]
        if b - a <= 0.0:
            continue
        mid = 0.5 * (a + b)
        n = advance_segment(
            y, p, a, b, mid < t_sup, mid < t_exh, counts, trace, ntrace, ws, out, modes, g0, g1
        )
        if n < 0:
            return -STATUS_TOO_MANY_STEPS
        total += n
    for j in range(L.N_STATE):
        if not math.isfinite(y[j]):
            return -STATUS_NONFINITE
    return total
