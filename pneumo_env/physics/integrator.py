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
  cut at the event. Each guard has its own slot, named in ``layout`` (``G_*``).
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
from pneumo_env.physics.rhs import determine_modes, port_pressure_difference, rhs
from pneumo_env.physics.valve import plunger_net_force

N_GUARDS = L.N_GUARDS
INACTIVE = L.INACTIVE
N_TRACE_COLS = L.N_TRACE_COLS  # t, state, coil voltages
EVENT_TIME_TOL = 1e-8  # s, bracket width at which event location stops
MAX_EVENT_ITER = 8
MAX_SUBSTEPS = 200_000  # per PWM segment; guards against a Zeno loop

# Failure codes; the status convention is written down once, in physics/run.py.
STATUS_OK = 0
STATUS_NONFINITE = 1  # a state became NaN or ±inf
STATUS_TOO_MANY_STEPS = 2  # more than MAX_SUBSTEPS substeps in one PWM segment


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


@njit(cache=True, error_model="numpy", inline="always")
def _valve_guards(y, p, k, on, modes, g):
    """Guards of valve k (the layout.G_* slots indexed by k): positive while its modes last.

    Written branch-free (every guard computed, then selected by mode) and inlined:
    a branchy version, or one called out of line, leaves numba's atomic array
    reference counting in the substep loop, which made the whole plant ~40 % slower
    (``benchmarks/bench_plant.py``). Same for :func:`_piston_guards`.
    """
    base = L.VALVE_BLOCK[k]
    current = y[L.VALVE_CURRENT[k]]
    lift = y[L.VALVE_LIFT[k]]
    armed = y[L.VALVE_ARMED[k]] > 0.5
    x_max = p[base + L.VP_X_MAX]
    x_open = p[base + L.VP_OPEN_THRESHOLD]
    blocks = p[base + L.VP_OFF_BLOCKS] > 0.5
    mode = modes[L.VALVE_MODE[k]]
    unblocked = modes[L.VALVE_BLOCKED[k]] == 0
    flying = mode == L.FLYING
    g[L.G_SEAT[k]] = lift if flying else INACTIVE
    g[L.G_FULL_LIFT[k]] = x_max - lift if flying else INACTIVE
    # An armed plunger crossing the open threshold: located, so that a short lift
    # peaking between two step ends is still counted.
    g[L.G_OPEN_THRESHOLD[k]] = x_open - lift if (flying & armed) else INACTIVE
    f = plunger_net_force(p, base, current, lift, 0.0, port_pressure_difference(y, p, k))
    g[L.G_LIFT_OFF[k]] = -f if mode == L.SEATED else INACTIVE
    g[L.G_RELEASE[k]] = f if mode == L.OPEN else INACTIVE
    g[L.G_COIL_ZERO[k]] = current if ((not on) & blocks & unblocked) else INACTIVE


@njit(cache=True, error_model="numpy", inline="always")
def _piston_guards(y, p, modes, g):
    """Guards of the piston: break-away while held; stops, reversal, band exit while sliding."""
    x = y[L.X_CYL]
    v = y[L.V_CYL]
    x_max = p[L.PC_X_CYL_MAX]
    f_s = p[L.PC_F_STATIC]
    band = p[L.PC_DV_KARNOPP]
    held = modes[L.M_PISTON_HELD] == 1
    direction = modes[L.M_PISTON_DIR]
    in_band = modes[L.M_BAND] == 1
    f_ext = external_force(p, x, y[L.P_CYL])
    if x <= 0.0:
        breakaway = f_s - f_ext
    elif x >= x_max:
        breakaway = f_s + f_ext
    else:
        breakaway = f_s - abs(f_ext)
    g[L.G_PISTON_BREAKAWAY] = breakaway if held else INACTIVE
    g[L.G_PISTON_LOW_STOP] = INACTIVE if held else x
    g[L.G_PISTON_HIGH_STOP] = INACTIVE if held else x_max - x
    g[L.G_PISTON_REVERSAL] = INACTIVE if held else v * direction
    # Leaving the Karnopp band (friction steps from F_s to F_c + b·Δv), located too.
    g[L.G_KARNOPP_EXIT] = band - abs(v) if (in_band & (not held)) else INACTIVE


@njit(cache=True, error_model="numpy")
def guards(y, p, on_sup, on_exh, modes, g):
    """All guard values (layout.G_*) for the modes frozen at the start of a substep."""
    _valve_guards(y, p, L.SUPPLY, on_sup, modes, g)
    _valve_guards(y, p, L.EXHAUST, on_exh, modes, g)
    _piston_guards(y, p, modes, g)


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


@njit(cache=True, error_model="numpy", inline="always")
def _project_valve(y, p, k, mode, counts):
    """Plastic impact on a stop, re-arming on the seat and opening count for valve k."""
    base = L.VALVE_BLOCK[k]
    x_slot = L.VALVE_LIFT[k]
    x_max = p[base + L.VP_X_MAX]
    if mode == L.FLYING:
        if y[x_slot] < 0.0:
            y[x_slot] = 0.0
            y[L.VALVE_VELOCITY[k]] = 0.0
        elif y[x_slot] > x_max:
            y[x_slot] = x_max
            y[L.VALVE_VELOCITY[k]] = 0.0
    armed = L.VALVE_ARMED[k]
    if y[x_slot] <= 0.0:
        y[armed] = 1.0
    elif y[armed] > 0.5 and y[x_slot] >= p[base + L.VP_OPEN_THRESHOLD]:
        y[armed] = 0.0
        counts[k] += 1
    # Current held at zero by the diode / clamp (it cannot reverse).
    i_slot = L.VALVE_CURRENT[k]
    if y[i_slot] < 0.0 and p[base + L.VP_OFF_BLOCKS] > 0.5:
        y[i_slot] = 0.0


@njit(cache=True, error_model="numpy")
def project(y, p, modes, counts):
    """Apply the mode transitions that the accepted substep ended on."""
    _project_valve(y, p, L.SUPPLY, modes[L.M_SUP], counts)
    _project_valve(y, p, L.EXHAUST, modes[L.M_EXH], counts)
    if modes[L.M_PISTON_HELD] == 1:
        return
    x = y[L.X_CYL]
    x_max = p[L.PC_X_CYL_MAX]
    if x < 0.0:
        y[L.X_CYL] = 0.0
        y[L.V_CYL] = 0.0
    elif x > x_max:
        y[L.X_CYL] = x_max
        y[L.V_CYL] = 0.0
    elif y[L.V_CYL] * modes[L.M_PISTON_DIR] < 0.0:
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
    base = L.VALVE_BLOCK[k]
    r = p[base + L.VP_R_COIL]
    ind = p[base + L.VP_L_SEATED]  # seated: L(0) of either coil model, no back-EMF (ẋ_p = 0)
    need = p[base + L.VP_F_PRELOAD] - p[base + L.VP_A_ORIFICE] * port_pressure_difference(y, p, k)
    if need <= 0.0:
        return 0.0
    i_lift = p[base + L.VP_X0] * math.sqrt(need / p[base + L.VP_K_MAG])
    i_inf = volt / r
    i0 = y[L.VALVE_CURRENT[k]]
    if i0 >= i_lift:
        return 0.0
    if i_inf <= i_lift:
        return math.inf
    return ind / r * math.log((i_inf - i0) / (i_inf - i_lift))


@njit(cache=True, error_model="numpy", inline="always")
def _quiet_coil(y, p, k, volt, dt):
    """Valve k's seated coil current advanced exactly by dt.

    Seated, ẋ_p = 0 and L = L(0) in either coil model (layout.VP_L_SEATED), so the
    circuit is a plain RL one and the exponential is its exact solution.
    """
    base = L.VALVE_BLOCK[k]
    i_slot = L.VALVE_CURRENT[k]
    y[i_slot] = _coil_exact(
        y[i_slot],
        volt,
        p[base + L.VP_R_COIL],
        p[base + L.VP_L_SEATED],
        p[base + L.VP_OFF_BLOCKS] > 0.5,
        dt,
    )


@njit(cache=True, error_model="numpy")
def quiet_advance(y, p, v_sup, v_exh, dt_max):
    """Advance a plant with both plungers seated and the piston held; exact.

    Returns the time advanced: ``dt_max`` or, earlier, the first lift-off instant.
    """
    dt = dt_max
    t_lift_sup = _time_to_lift(p, L.SUPPLY, y, v_sup)
    t_lift_exh = _time_to_lift(p, L.EXHAUST, y, v_exh)
    if t_lift_sup < dt:
        dt = t_lift_sup
    if t_lift_exh < dt:
        dt = t_lift_exh
    _quiet_coil(y, p, L.SUPPLY, v_sup, dt)
    _quiet_coil(y, p, L.EXHAUST, v_exh, dt)
    return dt


@njit(cache=True, error_model="numpy")
def _is_quiet(y, p, modes):
    if modes[L.M_SUP] != L.SEATED or modes[L.M_EXH] != L.SEATED or modes[L.M_PISTON_HELD] != 1:
        return False
    if y[L.X_SUP] != 0.0 or y[L.X_EXH] != 0.0:
        return False
    return p[L.PC_THERMAL] < 0.5 or y[L.T_GAS] == p[L.PC_T_AIR]


@njit(cache=True, error_model="numpy")
def _record(trace, ntrace, t, y, v_sup, v_exh):
    n = ntrace[0]
    if n >= trace.shape[0]:
        return
    trace[n, L.TRACE_TIME] = t
    for j in range(L.N_STATE):
        trace[n, L.TRACE_STATE + j] = y[j]
    trace[n, L.TRACE_VOLTAGE[L.SUPPLY]] = v_sup
    trace[n, L.TRACE_VOLTAGE[L.EXHAUST]] = v_exh
    ntrace[0] = n + 1


@njit(cache=True, error_model="numpy")
def coil_voltage(p, k, on):
    """Valve k's coil voltage in the PWM on-phase (``on``) or off-phase, (2.28a) and 5.7."""
    base = L.VALVE_BLOCK[k]
    return p[base + L.VP_V_ON] if on else p[base + L.VP_V_OFF]


@njit(cache=True, error_model="numpy")
def advance_segment(y, p, t0, t1, on_sup, on_exh, counts, trace, ntrace, ws, out, modes, g0, g1):
    """Advance from t0 to t1 (local period time) with constant coil voltages.

    Returns the number of substeps taken, or −1 if MAX_SUBSTEPS was exceeded.
    """
    v_sup = coil_voltage(p, L.SUPPLY, on_sup)
    v_exh = coil_voltage(p, L.EXHAUST, on_exh)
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
        flying = modes[L.M_SUP] == L.FLYING or modes[L.M_EXH] == L.FLYING
        if flying:
            h = p[L.PC_H_FINE]
        elif modes[L.M_PISTON_HELD] == 0:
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
    return np.empty((N_WORK_ROWS, N_WORK_COLS)), np.zeros(L.N_MODES, dtype=np.int64)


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
        Substeps taken (>= 0), or −STATUS_* on failure (see :mod:`pneumo_env.physics.run`).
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
    if work.shape[0] < N_WORK_ROWS or work.shape[1] < N_WORK_COLS or modes.shape[0] < L.N_MODES:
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
        coil_voltage(p, L.SUPPLY, t_sup > 0.0),
        coil_voltage(p, L.EXHAUST, t_exh > 0.0),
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
