"""Numba kernels of the episode engine: one env step for N episodes in one call.

The single env (N = 1) and the vector env share every line of the step arithmetic here:
actions to duties, the plant step (:func:`~pneumo_env.physics.integrator.step_period`), the
sensor reading, the reward and the observation. Arrays are indexed by episode (row) first
and packed so that a call unboxes few arrays:

* ``ep`` (float64, N × N_EP): per-episode scalars, columns ``EP_*``;
* ``ints`` (int64, N × N_INT): step counter and this step's openings, columns ``I_*``;
* ``hist`` (float64, N × (a + h + h·a)): previous action, position history, action history;
* ``cfg`` (float64): constants, slots ``C_*`` and the bound vectors at the offsets in ``off``;
* ``off`` (int64): the observation layout (:meth:`~pneumo_env.envs.observation.
  ObservationLayout.offsets`) followed by the ``cfg`` offsets, slots ``O_*``.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from pneumo_env.envs.observation import PRIVILEGED_STATES
from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import (
    N_TRACE_COLS,
    N_WORK_COLS,
    N_WORK_ROWS,
    step_period_ws,
)

# ep columns: per-episode scalars
EP_NOISE_STD = 0  # fraction of stroke, std of this episode's sensor noise
EP_MEASURED = 1  # fraction of stroke, the latest sensor reading
EP_RESISTANCE = 2  # 2 columns: supply, exhaust coil resistance / R_0 as measured (5.2)
EP_REWARD = 4  # the reward of the latest step
EP_TERMS = 5  # 3 columns: the reward's cost terms (pneumo_env.reward.REWARD_TERMS)
EP_DUTY = 8  # 2 columns: supply, exhaust duty applied in the latest step
EP_SUPPLY = 10  # (P_sup − P_atm) / (P_sup,0 − P_atm) of the episode's plant
EP_IDENT = 11  # N_IDENT_STATE (7) columns: the identification filter's averages, slots F_*
N_EP = 18

# ints columns
I_STEP = 0  # steps taken in this episode
I_OPENINGS = 1  # 2 columns: supply, exhaust openings in the latest step
N_INT = 3

# cfg slots (constants)
C_STROKE = 0  # m, piston stroke of the base parameters (positions are fractions of it)
C_QUANTIZATION = 1  # fraction of stroke, sensor quantisation step (0: none)
C_W_ERROR = 2  # reward weights, see pneumo_env.reward
C_W_OPENING = 3
C_W_DUTY = 4
C_SQUARED = 5  # 1: charge e² instead of |e|
C_SIGNED = 6  # 1: signed action (6.1)-(6.2), 0: two-channel
C_PRIVILEGED = 7  # 8 slots: observation.privileged_constants
C_IDENT_DECAY = 15  # forgetting factor λ = 1 − 1/identification_window of the filter
N_CFG_FIXED = 16

# off slots: ObservationLayout.offsets() ...
O_ACTION_DIM = 0
O_RESISTANCE = 1
O_HAS_RESISTANCE = 2
O_POS_HISTORY = 3
O_HISTORY = 4
O_ACT_HISTORY = 5
O_PRIVILEGED = 6
O_HAS_PRIVILEGED = 7
O_REF_HISTORY = 8
O_N_REF_HISTORY = 9
O_SIZE = 10
O_SUPPLY = 11
O_HAS_SUPPLY = 12
O_IDENT = 13
O_HAS_IDENT = 14
# ... then where the bound vectors start in cfg
O_OBS_LOW = 15
O_OBS_HIGH = 16
O_ACT_LOW = 17
O_ACT_HIGH = 18
N_OFF = 19

# identification-filter slots, relative to EP_IDENT: exponentially weighted averages
# (weight 1 − λ on the newest step) of what the ECU sees, see ``update_identification``
N_IDENT_STATE = 7
F_DX_SUP, F_D2_SUP, F_DX_EXH, F_D2_EXH, F_ON_SUP, F_ON_EXH, F_ERROR = range(N_IDENT_STATE)
IDENT_FREE = (0.02, 0.98)
"""[stroke] readings between which a step counts in the gains (outside: at an end stop)."""
IDENT_EPS = 1e-4
"""[duty²] regulariser of the least-squares gains: a gain is shrunk toward 0 until the
averaged squared duty of its valve is well above it (0 before the valve has been driven)."""

# privileged-constant slots (observation.privileged_constants), relative to C_PRIVILEGED
_P_ATM, _P_SPAN, _STROKE, _PERIOD, _SUP_STROKE, _EXH_STROKE, _I_SUP, _I_EXH = range(8)

STATUS_NAN_ACTION = -100
"""Returned by :func:`engine_step` when an active row's action is NaN (row in ``bad``)."""


@njit(cache=True, error_model="numpy")
def measure(position, noise_std, z, quantization):
    """The sensor reading of ``position`` [stroke]: Gaussian noise ``noise_std·z``, then
    quantisation (round half to even; ``+ 0.0`` turns a rounded −0.0 into 0.0)."""
    x = position
    if noise_std > 0.0:
        x += noise_std * z
    if quantization > 0.0:
        x = quantization * np.rint(x / quantization) + 0.0
    return x


@njit(cache=True, error_model="numpy")
def prepare_row(i, acts, clipped, ep, cfg, off):
    """Clip row ``i``'s action to the box and set its duties; False if the action is NaN.

    Signed mode (thesis (6.1)-(6.2)): ``u > 0`` drives the supply valve with duty ``u``,
    ``u < 0`` the exhaust valve with duty ``|u|``.
    """
    a = off[O_ACTION_DIM]
    lo = off[O_ACT_LOW]
    hi = off[O_ACT_HIGH]
    for j in range(a):
        v = acts[i, j]
        if v != v:
            return False
        low = cfg[lo + j]
        high = cfg[hi + j]
        clipped[i, j] = low if v < low else (high if v > high else v)
    if cfg[C_SIGNED] > 0.5:
        u = clipped[i, 0]
        ep[i, EP_DUTY] = u if u > 0.0 else 0.0
        ep[i, EP_DUTY + 1] = -u if u < 0.0 else 0.0
    else:
        ep[i, EP_DUTY] = clipped[i, 0]
        ep[i, EP_DUTY + 1] = clipped[i, 1]
    return True


@njit(cache=True, error_model="numpy")
def write_observation(i, ys, refs, ep, ints, hist, cfg, off, obs):
    """Row ``i`` of the observation, clipped to its bounds (layout: ``envs.observation``)."""
    d = off[O_SIZE]
    a = off[O_ACTION_DIM]
    h = off[O_HISTORY]
    buf = np.empty(d)
    k = ints[i, I_STEP]
    last = refs.shape[1] - 1
    ref = refs[i, min(k, last)]
    m = ep[i, EP_MEASURED]
    buf[0] = m
    buf[1] = ref
    buf[2] = ref - m
    for j in range(a):
        buf[3 + j] = hist[i, j]  # previous action
    if off[O_HAS_RESISTANCE] == 1:
        buf[off[O_RESISTANCE]] = ep[i, EP_RESISTANCE]
        buf[off[O_RESISTANCE] + 1] = ep[i, EP_RESISTANCE + 1]
    for j in range(h):
        buf[off[O_POS_HISTORY] + j] = hist[i, a + j]
    for j in range(h * a):
        buf[off[O_ACT_HISTORY] + j] = hist[i, a + h + j]
    if off[O_HAS_PRIVILEGED] == 1:
        s = off[O_PRIVILEGED]
        c = C_PRIVILEGED
        y = ys[i]
        buf[s + 0] = (y[PRIVILEGED_STATES[0]] - cfg[c + _P_ATM]) / cfg[c + _P_SPAN]
        buf[s + 1] = y[PRIVILEGED_STATES[1]] / cfg[c + _STROKE]
        buf[s + 2] = y[PRIVILEGED_STATES[2]] * cfg[c + _PERIOD] / cfg[c + _STROKE]
        buf[s + 3] = y[PRIVILEGED_STATES[3]] / cfg[c + _SUP_STROKE]
        buf[s + 4] = y[PRIVILEGED_STATES[4]] / cfg[c + _EXH_STROKE]
        buf[s + 5] = y[PRIVILEGED_STATES[5]] / cfg[c + _I_SUP]
        buf[s + 6] = y[PRIVILEGED_STATES[6]] / cfg[c + _I_EXH]
    for j in range(off[O_N_REF_HISTORY]):  # r_{t-1} ... r_{t-h_r}; before t = 0: r_0
        buf[off[O_REF_HISTORY] + j] = refs[i, min(max(k - 1 - j, 0), last)]
    if off[O_HAS_SUPPLY] == 1:
        buf[off[O_SUPPLY]] = ep[i, EP_SUPPLY]
    if off[O_HAS_IDENT] == 1:
        s = off[O_IDENT]
        f = EP_IDENT
        buf[s + 0] = ep[i, f + F_DX_SUP] / (ep[i, f + F_D2_SUP] + IDENT_EPS)
        buf[s + 1] = ep[i, f + F_DX_EXH] / (ep[i, f + F_D2_EXH] + IDENT_EPS)
        buf[s + 2] = ep[i, f + F_ON_SUP]
        buf[s + 3] = ep[i, f + F_ON_EXH]
        buf[s + 4] = ep[i, f + F_ERROR]
    lo = off[O_OBS_LOW]
    hi = off[O_OBS_HIGH]
    for j in range(d):
        v = buf[j]
        low = cfg[lo + j]
        high = cfg[hi + j]
        obs[i, j] = low if v < low else (high if v > high else v)


@njit(cache=True, error_model="numpy")
def update_identification(i, before, dm, error, ep, cfg):
    """One step of row ``i``'s identification filter (option ``identification_window``).

    Not a thesis equation: a recursive least-squares fit with forgetting factor λ of the
    per-valve gain k in Δm ≈ k·d (Δm the change of the measured position over the step
    [stroke], d the duty that valve was given in it; for the exhaust −Δm), fitted on the
    steps that start off the end stops (reading ``before`` inside :data:`IDENT_FREE`), plus
    the share of steps each valve was driven and the mean measured error ``error`` [stroke].
    Every input is what the ECU has (its own duties, its position sensor, its set-point), so
    the filter is realisable on it; it summarises ~1/(1 − λ) steps the position history does
    not reach: the plant's fill and vent strength (supply pressure, valve spread, friction)
    and a standing offset.
    """
    lam = cfg[C_IDENT_DECAY]
    g = 1.0 - lam
    f = EP_IDENT
    ds = ep[i, EP_DUTY]
    de = ep[i, EP_DUTY + 1]
    if IDENT_FREE[0] < before < IDENT_FREE[1]:  # at an end stop a duty moves nothing
        ep[i, f + F_DX_SUP] = lam * ep[i, f + F_DX_SUP] + g * dm * ds
        ep[i, f + F_D2_SUP] = lam * ep[i, f + F_D2_SUP] + g * ds * ds
        ep[i, f + F_DX_EXH] = lam * ep[i, f + F_DX_EXH] - g * dm * de
        ep[i, f + F_D2_EXH] = lam * ep[i, f + F_D2_EXH] + g * de * de
    ep[i, f + F_ON_SUP] = lam * ep[i, f + F_ON_SUP] + g * (1.0 if ds > 0.0 else 0.0)
    ep[i, f + F_ON_EXH] = lam * ep[i, f + F_ON_EXH] + g * (1.0 if de > 0.0 else 0.0)
    ep[i, f + F_ERROR] = lam * ep[i, f + F_ERROR] + g * error


@njit(cache=True, error_model="numpy")
def finish_row(i, ys, refs, clipped, z, ep, ints, hist, cfg, off, obs):
    """Everything of row ``i``'s step after the plant step.

    Advances the step counter, shifts the histories, measures the position (sensor noise
    ``z[i]`` drawn by the caller from the episode's generator), updates the identification
    filter if it is observed (:func:`update_identification`), computes the reward
    ``−(w_err·|e| + w_open·openings + w_duty·|u|)`` of :mod:`pneumo_env.reward` with the true
    error ``e = reference − position`` after the step, and writes the observation.
    """
    a = off[O_ACTION_DIM]
    h = off[O_HISTORY]
    ints[i, I_STEP] += 1
    # histories: positions t-1..t-h at a.., actions t-2..t-h-1 at a+h.. (a entries each)
    for j in range(h - 1, 0, -1):
        hist[i, a + j] = hist[i, a + j - 1]
        for m in range(a):
            hist[i, a + h + j * a + m] = hist[i, a + h + (j - 1) * a + m]
    if h > 0:
        hist[i, a] = ep[i, EP_MEASURED]
        for m in range(a):
            hist[i, a + h + m] = hist[i, m]
    for m in range(a):
        hist[i, m] = clipped[i, m]
    position = ys[i, L.X_CYL] / cfg[C_STROKE]
    before = ep[i, EP_MEASURED]
    ep[i, EP_MEASURED] = measure(position, ep[i, EP_NOISE_STD], z[i], cfg[C_QUANTIZATION])
    reference = refs[i, min(ints[i, I_STEP], refs.shape[1] - 1)]
    error = reference - position
    if off[O_HAS_IDENT] == 1:
        measured = ep[i, EP_MEASURED]
        update_identification(i, before, measured - before, reference - measured, ep, cfg)
    e = error * error if cfg[C_SQUARED] > 0.5 else abs(error)
    t0 = cfg[C_W_ERROR] * e
    t1 = cfg[C_W_OPENING] * (ints[i, I_OPENINGS] + ints[i, I_OPENINGS + 1])
    t2 = cfg[C_W_DUTY] * (ep[i, EP_DUTY] + ep[i, EP_DUTY + 1])
    ep[i, EP_TERMS] = t0
    ep[i, EP_TERMS + 1] = t1
    ep[i, EP_TERMS + 2] = t2
    ep[i, EP_REWARD] = -(t0 + t1 + t2)
    write_observation(i, ys, refs, ep, ints, hist, cfg, off, obs)


@njit(cache=True, error_model="numpy")
def idle_row(i, ep, ints):
    """An inactive row (an autoresetting sub-env): zero duties, openings, reward and terms."""
    for j in range(2):
        ep[i, EP_DUTY + j] = 0.0
        ints[i, I_OPENINGS + j] = 0
    ep[i, EP_REWARD] = 0.0
    for j in range(3):
        ep[i, EP_TERMS + j] = 0.0


@njit(cache=True, error_model="numpy")
def prepare(acts, clipped, active, ep, ints, cfg, off, bad):
    """:func:`prepare_row` for every active row (idle ones zeroed); False on a NaN action,
    whose row goes to ``bad[0]``."""
    for i in range(acts.shape[0]):
        if not active[i]:
            idle_row(i, ep, ints)
        elif not prepare_row(i, acts, clipped, ep, cfg, off):
            bad[0] = i
            return False
    return True


@njit(cache=True, error_model="numpy")
def finish(ys, refs, clipped, z, active, ep, ints, hist, cfg, off, obs):
    """:func:`finish_row` for every active row."""
    for i in range(ys.shape[0]):
        if active[i]:
            finish_row(i, ys, refs, clipped, z, ep, ints, hist, cfg, off, obs)


@njit(cache=True, error_model="numpy")
def copy_duties(ep, duties):
    """The (supply, exhaust) duty columns of ``ep`` into a contiguous (N, 2) array."""
    for i in range(ep.shape[0]):
        duties[i, 0] = ep[i, EP_DUTY]
        duties[i, 1] = ep[i, EP_DUTY + 1]


@njit(cache=True, error_model="numpy")
def engine_step(ys, ps, refs, acts, clipped, z, active, ep, ints, hist, cfg, off, obs, bad):
    """One env step of every active row, serially: actions, plant, measurement, reward, obs.

    Returns:
        0, or :data:`STATUS_NAN_ACTION` (row in ``bad[0]``, nothing stepped), or the negative
        status of a failed integration (:mod:`pneumo_env.physics.integrator`, row in
        ``bad[0]``).
    """
    if not prepare(acts, clipped, active, ep, ints, cfg, off, bad):
        return STATUS_NAN_ACTION
    trace = np.empty((0, N_TRACE_COLS))
    ntrace = np.zeros(1, dtype=np.int64)
    work = np.empty((N_WORK_ROWS, N_WORK_COLS))  # one workspace, borrowed by every period
    modes = np.empty(L.N_MODES, dtype=np.int64)
    for i in range(ys.shape[0]):
        if not active[i]:
            continue
        ints[i, I_OPENINGS] = 0
        ints[i, I_OPENINGS + 1] = 0
        status = step_period_ws(
            ys[i], ps[i], ep[i, EP_DUTY], ep[i, EP_DUTY + 1], ints[i, I_OPENINGS:], trace,
            ntrace, work, modes,
        )  # fmt: skip
        if status < 0:
            bad[0] = i
            return status
    finish(ys, refs, clipped, z, active, ep, ints, hist, cfg, off, obs)
    return 0
