"""Numba kernels of the episode engine: actions to duties, measurement, reward, observation.

The plant itself is stepped by :mod:`pneumo_env.physics.batch`; these kernels do the rest of
one env step for N episodes at once, so the single env (N = 1) and the vector env share every
line of the step arithmetic. Arrays are indexed by episode (row) first.

``cfg`` (float64) holds the step constants, named by the ``C_*`` slots below; ``off`` (int64)
holds the observation layout of :meth:`~pneumo_env.envs.observation.ObservationLayout.offsets`.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from pneumo_env.envs.observation import PRIVILEGED_STATES
from pneumo_env.physics import layout as L

# cfg slots
C_STROKE = 0  # m, piston stroke of the base parameters (positions are fractions of it)
C_QUANTIZATION = 1  # fraction of stroke, sensor quantisation step (0: none)
C_W_ERROR = 2  # reward weights, see pneumo_env.reward
C_W_OPENING = 3
C_W_DUTY = 4
C_SQUARED = 5  # 1: charge e² instead of |e|
C_SIGNED = 6  # 1: signed action (6.1)-(6.2), 0: two-channel
N_CFG = 7

# off slots (ObservationLayout.offsets)
O_ACTION_DIM = 0
O_RESISTANCE = 1
O_HAS_RESISTANCE = 2
O_POS_HISTORY = 3
O_HISTORY = 4
O_ACT_HISTORY = 5
O_PRIVILEGED = 6
O_HAS_PRIVILEGED = 7
O_SIZE = 8

# privileged-constant slots (observation.privileged_constants)
_P_ATM, _P_SPAN, _STROKE, _PERIOD, _SUP_STROKE, _EXH_STROKE, _I_SUP, _I_EXH = range(8)


@njit(cache=True, error_model="numpy")
def actions_to_duties(actions, cfg, active, low, high, clipped, duties):
    """Clip the (N, a) actions to the box and write the (supply, exhaust) duties.

    Signed mode (thesis (6.1)-(6.2)): ``u > 0`` drives the supply valve with duty ``u``,
    ``u < 0`` the exhaust valve with duty ``|u|``. Rows that are not ``active`` (an
    autoresetting sub-env) get zero duties.

    Returns:
        The first active row whose action holds a NaN, or −1.
    """
    n, a = actions.shape
    signed = cfg[C_SIGNED] > 0.5
    for i in range(n):
        duties[i, 0] = 0.0
        duties[i, 1] = 0.0
        if not active[i]:
            continue
        for j in range(a):
            v = actions[i, j]
            if v != v:
                return i
            clipped[i, j] = low[j] if v < low[j] else (high[j] if v > high[j] else v)
        if signed:
            u = clipped[i, 0]
            duties[i, 0] = u if u > 0.0 else 0.0
            duties[i, 1] = -u if u < 0.0 else 0.0
        else:
            duties[i, 0] = clipped[i, 0]
            duties[i, 1] = clipped[i, 1]
    return -1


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
def write_observation(i, ys, refs, k, measured, prev_action, resistance, pos_hist, act_hist,
                      priv, off, low, high, obs):  # fmt: skip
    """Row ``i`` of the observation, clipped to its bounds (layout: ``envs.observation``)."""
    d = off[O_SIZE]
    buf = np.empty(d)
    ref = refs[i, min(k[i], refs.shape[1] - 1)]
    buf[0] = measured[i]
    buf[1] = ref
    buf[2] = ref - measured[i]
    a = off[O_ACTION_DIM]
    for j in range(a):
        buf[3 + j] = prev_action[i, j]
    if off[O_HAS_RESISTANCE] == 1:
        buf[off[O_RESISTANCE]] = resistance[i, 0]
        buf[off[O_RESISTANCE] + 1] = resistance[i, 1]
    h = off[O_HISTORY]
    for j in range(h):
        buf[off[O_POS_HISTORY] + j] = pos_hist[i, j]
        for m in range(a):
            buf[off[O_ACT_HISTORY] + j * a + m] = act_hist[i, j, m]
    if off[O_HAS_PRIVILEGED] == 1:
        s = off[O_PRIVILEGED]
        y = ys[i]
        buf[s + 0] = (y[PRIVILEGED_STATES[0]] - priv[_P_ATM]) / priv[_P_SPAN]
        buf[s + 1] = y[PRIVILEGED_STATES[1]] / priv[_STROKE]
        buf[s + 2] = y[PRIVILEGED_STATES[2]] * priv[_PERIOD] / priv[_STROKE]
        buf[s + 3] = y[PRIVILEGED_STATES[3]] / priv[_SUP_STROKE]
        buf[s + 4] = y[PRIVILEGED_STATES[4]] / priv[_EXH_STROKE]
        buf[s + 5] = y[PRIVILEGED_STATES[5]] / priv[_I_SUP]
        buf[s + 6] = y[PRIVILEGED_STATES[6]] / priv[_I_EXH]
    for j in range(d):
        v = buf[j]
        obs[i, j] = low[j] if v < low[j] else (high[j] if v > high[j] else v)


@njit(cache=True, error_model="numpy")
def finish_step(ys, active, clipped, duties, counts, z, noise_std, refs, k, measured,
                prev_action, resistance, pos_hist, act_hist, cfg, priv, off, low, high,
                obs, rewards, terms):  # fmt: skip
    """Everything of one env step after the plant step, for the ``active`` rows.

    Advances the step counter, shifts the histories, measures the position (sensor noise
    ``z`` drawn by the caller from each episode's generator), computes the reward
    ``−(w_err·|e| + w_open·openings + w_duty·|u|)`` of :mod:`pneumo_env.reward` with the true
    error ``e = reference − position`` after the step, and writes the observation. Inactive
    rows get zero reward and terms (their observation is written by the reset).
    """
    n = ys.shape[0]
    a = off[O_ACTION_DIM]
    h = off[O_HISTORY]
    stroke = cfg[C_STROKE]
    for i in range(n):
        if not active[i]:
            rewards[i] = 0.0
            terms[i, 0] = 0.0
            terms[i, 1] = 0.0
            terms[i, 2] = 0.0
            continue
        k[i] += 1
        for j in range(h - 1, 0, -1):
            pos_hist[i, j] = pos_hist[i, j - 1]
            for m in range(a):
                act_hist[i, j, m] = act_hist[i, j - 1, m]
        if h > 0:
            pos_hist[i, 0] = measured[i]
            for m in range(a):
                act_hist[i, 0, m] = prev_action[i, m]
        for m in range(a):
            prev_action[i, m] = clipped[i, m]
        position = ys[i, L.X_CYL] / stroke
        measured[i] = measure(position, noise_std[i], z[i], cfg[C_QUANTIZATION])
        error = refs[i, min(k[i], refs.shape[1] - 1)] - position
        e = error * error if cfg[C_SQUARED] > 0.5 else abs(error)
        t0 = cfg[C_W_ERROR] * e
        t1 = cfg[C_W_OPENING] * (counts[i, 0] + counts[i, 1])
        t2 = cfg[C_W_DUTY] * (duties[i, 0] + duties[i, 1])
        terms[i, 0] = t0
        terms[i, 1] = t1
        terms[i, 2] = t2
        rewards[i] = -(t0 + t1 + t2)
        write_observation(i, ys, refs, k, measured, prev_action, resistance, pos_hist,
                          act_hist, priv, off, low, high, obs)  # fmt: skip
