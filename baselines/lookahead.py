"""Numba kernels of the lookahead oracle (:mod:`baselines.oracle`): the cost J(u) of every
candidate duty and the choice of the best, bit for bit what simulating every candidate over
the whole horizon with :func:`pneumo_env.physics.integrator.step_period` and taking the
first minimum gives, at a fraction of the cost.

Per candidate duty u, J(u) = Σ_k |r − x_k| / stroke + w_open·(openings), k = 1 … horizon,
with u held for ``hold`` periods and both valves shut after (see :mod:`baselines.oracle`).
Three savings, each exact:

1. **Early termination.** Every term of J is non-negative and the opening count only grows,
   so the partial cost (periods done so far + w_open·openings so far) never exceeds the final
   one, also in floating point (adding a non-negative number and multiplying by w_open >= 0
   are monotone). A candidate stops as soon as its partial cost exceeds the best complete
   cost, or equals it while the best has the lower index (the first minimum wins): it cannot
   be chosen. The check runs after every period and after every substep that counts an
   opening, so a candidate that would open a valve while the best cost is below w_open stops
   at the opening instant, in the middle of its first period.
2. **Shared on-phase.** Candidates on the same valve differ in period 1 only in the end
   u·T of the valve's on-phase segment; the integrator's iterations from t = 0 are identical
   for all of them until one's end would change an iteration (it truncates a substep, ends the
   quiet step early or ends the loop). So the on-phase is integrated once, for the largest
   duty; each smaller duty forks off at the start of the first iteration it cannot share and
   continues alone from that exact loop state (:func:`segment`). Early termination applies
   to the shared part too (the candidates still in it have the same partial cost).
3. **Order and rows.** The previous period's choice and u = 0 are evaluated first, so the
   bound is tight early (the order never changes the choice). Rows (environments) are
   independent: :func:`choose_serial` runs them one after the other, :func:`choose_parallel`
   in ``numba.prange`` (the candidates of one row stay sequential: the bound and the shared
   on-phase are).

:func:`segment` and :func:`period` are ``advance_segment`` and ``step_period`` of
:mod:`pneumo_env.physics.integrator` without the trace, resumable from a loop state and
with the two checks above; ``tests/baselines/test_oracle.py`` holds them bit-identical to the
integrator on recorded and random states. A change of the integrator's loop must be made
here too (that test fails otherwise).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import (
    MAX_SUBSTEPS,
    N_GUARDS,
    STATUS_NONFINITE,
    STATUS_TOO_MANY_STEPS,
    _is_quiet,
    coil_voltage,
    event_step,
    guards,
    project,
    quiet_advance,
)
from pneumo_env.physics.rhs import determine_modes

ABORTED = -3
"""Status of a candidate stopped early: it can no longer be chosen."""
FAILED_COST = 1e300
"""J of a candidate whose simulation failed (plus w_open·openings, as before)."""
FORK_T = L.N_STATE
FORK_STEPS = L.N_STATE + 1
FORK_QUIET = L.N_STATE + 2
FORK_SIZE = L.N_STATE + 3
"""A fork row: the state, then the loop state (t, substeps so far, quiet step allowed)."""


@njit(cache=True, error_model="numpy")
def can_stop(cost, openings, weight, bound, strict):
    """True if a partial cost (``cost`` so far, ``openings`` so far) cannot beat ``bound``.

    ``strict``: the bound's candidate has the lower index, so a tie loses too.
    """
    part = cost + weight * openings
    return part > bound or (strict and part >= bound)


@njit(cache=True, error_model="numpy")
def _save_fork(forks, fork_counts, i, y, t, steps, quiet_ok, counts):
    for j in range(L.N_STATE):
        forks[i, j] = y[j]
    forks[i, FORK_T] = t
    forks[i, FORK_STEPS] = steps
    forks[i, FORK_QUIET] = 1.0 if quiet_ok else 0.0
    fork_counts[i, 0] = counts[0]
    fork_counts[i, 1] = counts[1]


@njit(cache=True, error_model="numpy")
def segment(y, p, t, steps, quiet_ok, ends, on_sup, on_exh, counts, forks, fork_counts,
            cost, weight, bound, index, best_index, scratch):  # fmt: skip
    """``advance_segment`` from loop state (t, steps, quiet_ok) for segment ends ``ends``.

    ``ends`` (ascending) are the segment ends of several candidates that share the start
    state and the coil voltages; ``y`` is advanced for the last (largest). Candidate i < last
    leaves at the start of the first iteration its own run would do differently; that
    iteration's start (state, t, substeps, quiet flag, openings) goes to ``forks[i]`` and
    ``fork_counts[i]``, from where :func:`period` continues it alone. One end: plain
    ``advance_segment``. ``index`` holds the candidates' indices (ascending), for ties.

    Returns:
        (status, forked): status = substeps of the last candidate (>= 0; then every candidate
        has a fork row, the last one its end state), −1 (too many substeps) or ABORTED
        (early termination); in both, candidates ``forked`` … last share that outcome.
    """
    ws, out, modes, g0, g1, y_pre = scratch
    m = ends.shape[0]
    t1 = ends[m - 1]
    v_sup = coil_voltage(p, L.SUPPLY, on_sup)
    v_exh = coil_voltage(p, L.EXHAUST, on_exh)
    nf = 0
    while True:
        while nf < m - 1 and not ends[nf] - t > 1e-13:  # its loop ends here
            _save_fork(forks, fork_counts, nf, y, t, steps, quiet_ok, counts)
            nf += 1
        if not t1 - t > 1e-13:
            break
        steps += 1
        if steps > MAX_SUBSTEPS:
            return -1, nf
        determine_modes(y, p, on_sup, on_exh, modes)
        if quiet_ok and _is_quiet(y, p, modes):
            if nf < m - 1:
                y_pre[:] = y
            dt = quiet_advance(y, p, v_sup, v_exh, t1 - t)
            # Shared iff the candidate's own quiet step (to min(its end, lift-off)) is dt.
            while nf < m - 1 and not dt < ends[nf] - t:
                _save_fork(forks, fork_counts, nf, y_pre, t, steps - 1, True, counts)
                nf += 1
            t = t1 if dt >= t1 - t else t + dt
            quiet_ok = False  # a lift-off is due: take a regular substep next
            continue
        quiet_pre = quiet_ok
        quiet_ok = True
        flying = modes[L.M_SUP] == L.FLYING or modes[L.M_EXH] == L.FLYING
        if flying:
            h = p[L.PC_H_FINE]
        elif modes[L.M_PISTON_HELD] == 0:
            h = p[L.PC_H_PISTON]
        else:
            h = p[L.PC_H_COARSE]
        # Shared iff the candidate's own substep is not truncated at its end.
        while nf < m - 1 and not h < ends[nf] - t:
            _save_fork(forks, fork_counts, nf, y, t, steps - 1, quiet_pre, counts)
            nf += 1
        if h > t1 - t:
            h = t1 - t
        guards(y, p, on_sup, on_exh, modes, g0)
        taken = event_step(y, p, on_sup, on_exh, v_sup, v_exh, modes, h, out, ws, g0, g1)
        for j in range(y.shape[0]):
            y[j] = out[j]
        before = counts[0] + counts[1]
        project(y, p, modes, counts)
        openings = counts[0] + counts[1]
        if openings != before and can_stop(cost, openings, weight, bound, index[nf] > best_index):
            return ABORTED, nf
        t = t1 if taken >= t1 - t else t + taken
    while nf < m:
        _save_fork(forks, fork_counts, nf, y, t, steps, quiet_ok, counts)
        nf += 1
    return steps, nf


@njit(cache=True, error_model="numpy")
def period(y, p, duty_sup, duty_exh, seg0, t, steps, quiet_ok, counts, cost, weight, bound,
           index, best_index, scratch):  # fmt: skip
    """``step_period`` (no trace) from loop state (t, steps, quiet_ok) inside segment ``seg0``
    (0, 0.0, 0, True: a whole period), with early termination.

    Returns:
        0, −STATUS_* (as ``step_period``'s failures) or ABORTED.
    """
    prd = p[L.PC_PERIOD]
    t_sup = duty_sup * prd  # (2.28a): high for t <= u·T
    t_exh = duty_exh * prd
    edges = (0.0, min(t_sup, t_exh), max(t_sup, t_exh), prd)
    ends = np.empty(1)
    forks = np.empty((1, FORK_SIZE))
    fork_counts = np.empty((1, 2), dtype=np.int64)
    for s in range(seg0, 3):
        a = edges[s]
        b = edges[s + 1]
        if b - a <= 0.0:
            continue
        if s > seg0:
            t, steps, quiet_ok = a, 0, True
        mid = 0.5 * (a + b)
        ends[0] = b
        status, _ = segment(
            y, p, t, steps, quiet_ok, ends, mid < t_sup, mid < t_exh, counts, forks,
            fork_counts, cost, weight, bound, index, best_index, scratch,
        )  # fmt: skip
        if status == ABORTED:
            return ABORTED
        if status < 0:
            return -STATUS_TOO_MANY_STEPS
    for j in range(L.N_STATE):
        if not math.isfinite(y[j]):
            return -STATUS_NONFINITE
    return 0


@njit(cache=True, error_model="numpy")
def finish_cost(y, counts, p, reference_m, rate_m, u, seg0, t, steps, quiet_ok, hold, horizon,
                weight, bound, index, best_index, scratch):  # fmt: skip
    """J(u) from a loop state inside period 1 (see :func:`period`); ``y`` and ``counts`` are
    advanced in place. Returns inf if the candidate stopped early (it cannot be chosen).

    The reference at the end of period k is ``reference_m + k·rate_m`` clipped to the stroke
    (``rate_m`` 0: the present reference held; the sum is then exactly ``reference_m``)."""
    stroke = p[L.PC_X_CYL_MAX]
    duty_sup, duty_exh = max(u, 0.0), max(-u, 0.0)
    cost = 0.0
    status = period(
        y, p, duty_sup, duty_exh, seg0, t, steps, quiet_ok, counts, cost, weight, bound,
        index, best_index, scratch,
    )  # fmt: skip
    k = 0
    while True:
        if status == ABORTED:
            return np.inf
        if status < 0:
            cost = FAILED_COST
            break
        r = min(max(reference_m + (k + 1) * rate_m, 0.0), stroke)
        cost += abs(r - y[L.X_CYL]) / stroke
        if can_stop(cost, counts[0] + counts[1], weight, bound, index[0] > best_index):
            return np.inf
        k += 1
        if k >= horizon:
            break
        ds, de = (duty_sup, duty_exh) if k < hold else (0.0, 0.0)
        status = period(
            y, p, ds, de, 0, 0.0, 0, True, counts, cost, weight, bound, index, best_index,
            scratch,
        )  # fmt: skip
    return cost + weight * (counts[0] + counts[1])


@njit(cache=True, error_model="numpy")
def better(cost, i, best_cost, best_index):
    """``np.argmin``'s order: a NaN first, then the smaller cost, then the lower index."""
    a = -1.0 if math.isnan(cost) else cost
    b = -1.0 if math.isnan(best_cost) else best_cost
    return a < b or (a == b and i < best_index)


@njit(cache=True, error_model="numpy")
def _scratch():
    n = L.N_STATE
    ws = (np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n))
    modes = np.zeros(L.N_MODES, dtype=np.int64)
    return ws, np.empty(n), modes, np.empty(N_GUARDS), np.empty(N_GUARDS), np.empty(n)


@njit(cache=True, error_model="numpy")
def choose_row(y0, p, reference_m, rate_m, candidates, hold, horizon, weight, first, prune,
               costs):  # fmt: skip
    """Index of the candidate with the smallest J from state ``y0`` (not modified); ties: the
    lower index. ``first``: the candidate to evaluate first (e.g. the previous choice);
    ``rate_m``: the reference's assumed change per period [m] (:func:`finish_cost`).

    ``costs`` (one per candidate) receives each J, inf for a candidate stopped early;
    ``prune`` False switches early termination off (every J complete; for tests).
    """
    m = candidates.shape[0]
    scratch = _scratch()
    done = np.zeros(m, dtype=np.bool_)
    best_cost, best = np.inf, m
    one = np.empty(1, dtype=np.int64)
    zero = -1
    for i in range(m):
        if candidates[i] == 0.0:
            zero = i
            break
    # Alone: the previous choice, u = 0, and any duty whose on-phase is not (on, off)/(off, on).
    prd = p[L.PC_PERIOD]
    for i in range(-2, m):
        c = first if i == -2 else (zero if i == -1 else i)
        if c < 0 or c >= m or done[c]:
            continue
        u = candidates[c]
        t_on = max(u, 0.0) * prd if u > 0.0 else max(-u, 0.0) * prd
        if i >= 0 and u != 0.0 and 0.5 * (0.0 + t_on) < t_on:
            continue  # a regular duty: its valve's group below
        done[c] = True
        one[0] = c
        costs[c] = finish_cost(
            y0.copy(), np.zeros(2, dtype=np.int64), p, reference_m, rate_m, u, 0, 0.0, 0, True,
            hold, horizon, weight, best_cost if prune else np.inf, one, best if prune else m,
            scratch,
        )  # fmt: skip
        if better(costs[c], c, best_cost, best):
            best_cost, best = costs[c], c
    # Each valve's remaining candidates share period 1's on-phase segment [0, u·T].
    for sign in (1.0, -1.0):
        count = 0
        for i in range(m):
            if not done[i] and candidates[i] * sign > 0.0:
                count += 1
        if count == 0:
            continue
        members = np.empty(count, dtype=np.int64)
        ends = np.empty(count)
        count = 0
        for i in range(m):  # ascending |u|, so ascending ends and indices
            if not done[i] and candidates[i] * sign > 0.0:
                members[count] = i
                ends[count] = max(sign * candidates[i], 0.0) * prd
                count += 1
        forks = np.empty((count, FORK_SIZE))
        fork_counts = np.zeros((count, 2), dtype=np.int64)
        y = y0.copy()
        counts = np.zeros(2, dtype=np.int64)
        status, forked = segment(
            y, p, 0.0, 0, True, ends, sign > 0.0, sign < 0.0, counts, forks, fork_counts, 0.0,
            weight, best_cost if prune else np.inf, members, best if prune else m, scratch,
        )  # fmt: skip
        for j in range(count):
            c = members[j]
            if j < forked:
                one[0] = c
                costs[c] = finish_cost(
                    forks[j, : L.N_STATE].copy(), fork_counts[j].copy(), p, reference_m, rate_m,
                    candidates[c], 1, forks[j, FORK_T], int(forks[j, FORK_STEPS]),
                    forks[j, FORK_QUIET] > 0.5, hold, horizon, weight,
                    best_cost if prune else np.inf, one, best if prune else m, scratch,
                )  # fmt: skip
            elif status == ABORTED:
                costs[c] = np.inf
            else:  # the shared part failed: so would each candidate's own run
                costs[c] = FAILED_COST + weight * (counts[0] + counts[1])
            if better(costs[c], c, best_cost, best):
                best_cost, best = costs[c], c
    return best


@njit(cache=True, error_model="numpy")
def choose_serial(states, ps, references_m, rates_m, candidates, hold, horizon, weight, first,
                  chosen):  # fmt: skip
    """:func:`choose_row` for every row, one after the other; result in ``chosen``."""
    costs = np.empty(candidates.shape[0])
    for r in range(states.shape[0]):
        chosen[r] = choose_row(
            states[r], ps[r], references_m[r], rates_m[r], candidates, hold, horizon, weight,
            first[r],
            True, costs,
        )  # fmt: skip


@njit(cache=True, error_model="numpy", parallel=True)
def choose_parallel(states, ps, references_m, rates_m, candidates, hold, horizon, weight, first,
                    chosen):  # fmt: skip
    """:func:`choose_row` for every row, rows in parallel (``numba.prange``)."""
    for r in prange(states.shape[0]):
        chosen[r] = choose_row(
            states[r], ps[r], references_m[r], rates_m[r], candidates, hold, horizon, weight,
            first[r], True, np.empty(candidates.shape[0]),
        )  # fmt: skip


@njit(cache=True, error_model="numpy")
def reference_costs(y0, p, reference_m, rate_m, candidates, hold, horizon, weight, out):
    """J of every candidate, each simulated over the whole horizon (no saving): the cost
    the oracle minimises, for analysis and tests."""
    scratch = _scratch()
    one = np.empty(1, dtype=np.int64)
    for c in range(candidates.shape[0]):
        one[0] = c
        out[c] = finish_cost(
            y0.copy(), np.zeros(2, dtype=np.int64), p, reference_m, rate_m, candidates[c], 0, 0.0,
            0, True, hold, horizon, weight, np.inf, one, candidates.shape[0], scratch,
        )  # fmt: skip


@njit(cache=True, error_model="numpy")
def first_period_states(y0, p, candidates, states, counts, status):
    """The end state of period 1 of every non-zero candidate by way of the shared on-phase
    (:func:`segment` forks, then :func:`period`), as :func:`choose_row` computes it: for
    tests against ``step_period``. Rows of zero duties are left untouched."""
    m = candidates.shape[0]
    scratch = _scratch()
    prd = p[L.PC_PERIOD]
    one = np.empty(1, dtype=np.int64)
    for sign in (1.0, -1.0):
        count = 0
        for i in range(m):
            if candidates[i] * sign > 0.0:
                count += 1
        if count == 0:
            continue
        members = np.empty(count, dtype=np.int64)
        ends = np.empty(count)
        count = 0
        for i in range(m):
            if candidates[i] * sign > 0.0:
                members[count] = i
                ends[count] = max(sign * candidates[i], 0.0) * prd
                count += 1
        forks = np.empty((count, FORK_SIZE))
        fork_counts = np.zeros((count, 2), dtype=np.int64)
        y = y0.copy()
        shared = np.zeros(2, dtype=np.int64)
        code, forked = segment(
            y, p, 0.0, 0, True, ends, sign > 0.0, sign < 0.0, shared, forks, fork_counts, 0.0,
            0.0, np.inf, members, m, scratch,
        )  # fmt: skip
        for j in range(count):
            c = members[j]
            if j >= forked:
                status[c] = -STATUS_TOO_MANY_STEPS
                continue
            u = candidates[c]
            states[c] = forks[j, : L.N_STATE]
            counts[c] = fork_counts[j]
            one[0] = c
            status[c] = period(
                states[c], p, max(u, 0.0), max(-u, 0.0), 1, forks[j, FORK_T],
                int(forks[j, FORK_STEPS]), forks[j, FORK_QUIET] > 0.5, counts[c], 0.0, 0.0,
                np.inf, one, m, scratch,
            )  # fmt: skip
