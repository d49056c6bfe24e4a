"""Model-based lookahead "oracle": a privileged reference controller, not a realisable one.

What it does
------------
It reads the true plant state and the episode's plant parameters (see *State source*). Every
PWM period, for every row (environment) and every candidate signed duty u of the grid
``candidates`` (default 41 duties −1, −0.95, …, 1), it simulates the numba plant from a copy
of the present state: ``hold_periods`` periods at u (default 1), then both valves shut, to a
horizon of ``horizon`` periods (default 8, 160 ms), and scores

    J(u) = Σ_{k=1..horizon} |r_k − x_k| / stroke  +  w_open · openings(u)

with r_k the reference *held at its present value* r (the oracle does not see the future
reference; with ``reference_model="ramp"`` r_k = r + k·d, d the rate of the last two
changes, see :class:`OracleConfig`), x_k the true piston position at the end of period k and
openings(u) the valve openings the plant counts in the horizon (w_open = ``opening_weight``,
default 0.02, in fraction of stroke × period per opening). It applies the u with the
smallest J; ties go to the candidate first in the order of increasing |u| (a stable sort of
the configured grid: on the default grid −u before +u), so u = 0 wins every tie with it. The
search is exact but cheap (:mod:`baselines.lookahead`: early termination, a shared on-phase
per valve, rows optionally in parallel): it returns the choice of simulating all candidates
in full, bit for bit.

What it is not: an upper bound
------------------------------
J is a receding-horizon surrogate, not the scoreboard's metric, so other controllers can
beat the oracle on (4.1)/(4.2):

* it does not see the future reference: while the reference ramps it plans for a
  constant one (``reference_model="ramp"`` extrapolates the last changes instead), and it
  cannot start a move before a step;
* its horizon is short (8 periods) and its plan is one pulse then coasting: a sequence of
  pulses, or a pulse whose benefit shows after 160 ms, is invisible to it;
* its grid is coarse (0.05 duty) where it matters: a valve opens only above ≈ 0.2-0.3 duty,
  and the piston's response to one more 0.05 there is large, so the best small correction
  is often between two grid points. ``OracleConfig.fine_band = (0.15, 0.40, 0.01)`` adds
  the duties in between: with w_open 0.01 (``configs/oracle/oracle_fine.yaml``) it has
  0.371 % / 276 openings per min on the validation seeds against the default's 0.460 / 219
  (``docs/agents.md``, "A more accurate teacher"), at ≈ 1.4× the search time;
* J trades position error against openings (w_open) and sums |e| over the horizon, while
  (4.1) is the mean |e| over the cycle with openings counted apart.

Measured, first 300 s of the driving case, seed 0, the tuned configs of commit 64b1dec
(tuned on the v0 plant), (4.1) / (4.2) / openings:

* v0 plant (``run_episode(policy, "PneumoDrivingCase-v0", n_steps=15000)``,
  :mod:`pneumo_env.evaluation.runner`): oracle 0.158 % / 13.2 % / 158, P + feedforward
  0.108 % / 28.4 % / 214, PID 0.146 % / 14.5 % / 220;
* v1 plant (``python -m pneumo_env.evaluation.cli --policies oracle pid fuzzy_i p_feedforward
  --scenarios driving --duration 300``): oracle 0.162 % / 13.5 % / 170, PID 0.119 % /
  13.7 % / 254, fuzzy-I 0.147 % / 14.6 % / 246.

Realisable controllers beat it on the mean error (4.1); it keeps the largest error (4.2) and
the opening count low, which is what J weighs.

State source
------------
``observe(env, info)`` after ``reset`` and after every ``step`` (the evaluation runner does
it): the true state from ``info["state"]`` (the documented full state, SI units, by
:data:`pneumo_env.physics.layout.STATE_NAMES`; floats for a single env, arrays over the
sub-envs for :class:`~pneumo_env.envs.vector.PneumoActuatorVectorEnv`) and the plant
parameters from ``env.unwrapped.params`` (a :class:`~pneumo_env.params.PlantParams`, or the
vector env's list of them). ``predict`` then takes the matching observation batch, one row
per plant state.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numba
import numpy as np

from baselines.base import ClassicController, check_field
from baselines.lookahead import choose_parallel, choose_serial
from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L

VALVE_GROUPS = {
    "coils": ("coil_temperature_k", "coil_resistance_ohm"),
    "diodes": ("off_phase",),
    "valve_spread": ("discharge_coefficient", "spring_preload_n"),
}
"""The randomised :class:`~pneumo_env.params.ValveParams` fields of each parameter group
(both valves), as :mod:`pneumo_env.randomization` draws them."""
PLANT_GROUPS = ("supply_pressure", "friction")
"""The randomised plant-level groups: ``supply_pressure_pa``; the cylinder's static, Coulomb
and viscous friction (``friction_scale``)."""
GROUPS = (*VALVE_GROUPS, *PLANT_GROUPS)
REFERENCE_MODELS = ("hold", "ramp")
PLAN_ON = ("true", "nominal", "coils", *(f"nominal_{g}" for g in GROUPS))


@dataclass(frozen=True, slots=True)
class OracleConfig:
    """Candidate grid, horizon and cost weight."""

    candidates: tuple[float, ...] = tuple(np.round(np.linspace(-1.0, 1.0, 41), 3).tolist())
    """Signed duties tried every period [-]; must contain 0."""
    horizon: int = 8
    """Periods simulated per candidate [-]."""
    hold_periods: int = 1
    """Periods the candidate is held before coasting [-]."""
    opening_weight: float = 0.02
    """w_open: cost of one opening in (fraction of stroke × period) [-]."""
    fine_band: tuple[float, ...] = ()
    """``(lo, hi, step)``: also try ±lo, ±(lo + step), …, ±hi [-] (empty: off). The valves
    open only above ≈ 0.2-0.3 duty, so where the piston's response is steepest the default
    0.05 grid is coarse; ``(0.15, 0.40, 0.01)`` adds 40 candidates there."""
    reference_model: str = "hold"
    """The reference it plans for over the horizon: ``"hold"`` (the present reference held;
    the default, and the oracle of every result before it) or ``"ramp"`` (extrapolated at
    the rate d = minmod(r − r₋₁, r₋₁ − r₋₂): the smaller of the last two changes per period
    if they have the same sign, else 0, so a step is held, not extrapolated; r_k = r + k·d,
    clipped to the stroke). The ramp uses only past set-points, which the ECU knows: an agent
    observing ``reference_history`` 2 has the same information. It suits a short horizon:
    the plan is one pulse then coasting, which cannot follow a ramp for long."""
    plan_on: str = "true"
    """The parameters it plans with: ``"true"`` (the episode's randomised plant),
    ``"nominal"`` (the env's base parameters, the centre of its randomisation, with the true
    state still: a diagnostic of what knowing the plant's parameters is worth) or ``"coils"``
    (the base parameters with each coil's true temperature and R_0: what the ECU's
    coil-resistance measurement (5.2) tells it, the rest nominal) or ``"nominal_<group>"``
    (the true parameters except one group at its base value; groups :data:`GROUPS`: what
    knowing that group is worth)."""

    def __post_init__(self) -> None:
        o = "OracleConfig"
        if not self.candidates or 0.0 not in self.candidates:
            raise ValueError(f"{o}.candidates={self.candidates!r} must be non-empty and hold 0")
        for u in self.candidates:
            check_field(o, "candidates[i]", u, -1.0, 1.0)
        check_field(o, "horizon", self.horizon, 1, 1000)
        check_field(o, "hold_periods", self.hold_periods, 1, self.horizon)
        check_field(o, "opening_weight", self.opening_weight, 0.0, 1e6)
        if self.reference_model not in REFERENCE_MODELS:
            raise ValueError(
                f"{o}.reference_model={self.reference_model!r} must be one of {REFERENCE_MODELS}"
            )
        if self.plan_on not in PLAN_ON:
            raise ValueError(f"{o}.plan_on={self.plan_on!r} must be one of {PLAN_ON}")
        if self.fine_band:
            if len(self.fine_band) != 3:
                raise ValueError(
                    f"{o}.fine_band={self.fine_band!r} must be empty or (lo, hi, step)"
                )
            lo, hi, step = self.fine_band
            check_field(o, "fine_band[0] (lo)", lo, 0.0, 1.0)
            check_field(o, "fine_band[1] (hi)", hi, lo, 1.0)
            check_field(o, "fine_band[2] (step)", step, 1e-3, 1.0)

    def grid(self) -> np.ndarray:
        """Every candidate duty: ``candidates`` and the ``fine_band``, each value once, sorted."""
        values = set(np.round(self.candidates, 6).tolist())
        if self.fine_band:
            lo, hi, step = self.fine_band
            band = lo + step * np.arange(int(np.floor((hi - lo) / step + 1e-9)) + 1)
            values |= set(np.round(np.concatenate([band, -band]), 6).tolist())
        return np.array(sorted(values), dtype=np.float64)


def minmod(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The smaller of ``a`` and ``b`` in magnitude where they have the same sign, else 0."""
    return np.where(a * b > 0.0, np.sign(a) * np.minimum(np.abs(a), np.abs(b)), 0.0)


def _with_groups(into: PlantParams, source: PlantParams, groups: Sequence[str]) -> PlantParams:
    """``into`` with the fields of ``groups`` (:data:`GROUPS`) taken from ``source``."""
    valves = {}
    for name in ("supply", "exhaust"):
        fields = [f for g in groups for f in VALVE_GROUPS.get(g, ())]
        src = getattr(source, name)
        valves[name] = dataclasses.replace(
            getattr(into, name), **{f: getattr(src, f) for f in fields}
        )
    changes: dict[str, Any] = dict(valves)
    if "supply_pressure" in groups:
        changes["supply_pressure_pa"] = source.supply_pressure_pa
    if "friction" in groups:
        c = source.cylinder
        changes["cylinder"] = dataclasses.replace(
            into.cylinder, static_friction_n=c.static_friction_n,
            coulomb_friction_n=c.coulomb_friction_n,
            viscous_friction_n_s_per_m=c.viscous_friction_n_s_per_m,
        )  # fmt: skip
    return dataclasses.replace(into, **changes)


class OracleController(ClassicController):
    """Lookahead on the true plant (privileged), for a single env or a batch of envs.

    Args:
        config: the oracle's config (default :class:`OracleConfig`).
        params: plant parameters used until :meth:`observe` sees an env that has them.
        parallel: search the rows of a batch in parallel (``numba.prange``, numba's thread
            count). Off by default: on a machine whose cores are busy (other processes, Ray
            workers) numba's default OpenMP layer spins and a 2-thread search measured 2-4×
            slower than the serial one (``benchmarks/bench_controllers.py``); the choice is the
            same either way.
    """

    name = "oracle"
    state_columns = ("previous_choice", "previous_reference", "previous_change")
    """The candidate chosen last period (evaluated first: it only speeds up the search), the
    last period's reference [stroke] (NaN at an episode's start) and its change from the one
    before [stroke] (``reference_model`` "ramp" extrapolates from them)."""

    def __init__(
        self,
        config: OracleConfig | None = None,
        params: PlantParams | None = None,
        parallel: bool = False,
    ) -> None:
        super().__init__(config or OracleConfig())
        self.parallel = bool(parallel)
        c = self.config
        grid = np.array(c.candidates, dtype=np.float64) if not c.fine_band else c.grid()
        order = np.argsort(np.abs(grid), kind="stable")
        self._candidates = grid[order]
        self._default_params = params or PlantParams()
        self._states: np.ndarray | None = None
        """(n, N_STATE) true plant states from :meth:`observe`."""
        self._ps = self._default_params.to_array()[None, :]
        """(n, N_PARAMS) each row's parameter vector."""
        self._sources: list[Any] = [self._default_params]
        """The PlantParams each row of ``_ps`` came from (converted once, not every step)."""
        self._plan_cache: dict[int, tuple[Any, Any, PlantParams]] = {}
        """``plan_on`` other than "true" and "nominal": id(true parameters) -> (true, base, planned
        parameters)."""

    def _initial_state(self) -> np.ndarray:
        return np.array([0.0, np.nan, 0.0])  # no previous reference at an episode's start

    def observe(self, env: Any, info: dict[str, Any]) -> None:
        """Take the true states from ``info["state"]`` and the parameters from ``env``
        (``env.params``; with ``plan_on`` ``"nominal"`` or ``"coils"``, parameters made from
        its ``base_params``, :meth:`_planned`).

        Raises:
            ValueError: the env's parameter list does not have one entry per state.
        """
        state = info["state"]
        columns = [np.asarray(state[name], dtype=np.float64).reshape(-1) for name in L.STATE_NAMES]
        self._states = np.ascontiguousarray(np.stack(columns, axis=1))
        n = self._states.shape[0]
        base = getattr(env, "unwrapped", env)
        params = getattr(base, "params", None)
        if self.config.plan_on != "true" and getattr(base, "base_params", None) is not None:
            params = self._planned(params, base.base_params)
        if isinstance(params, PlantParams):
            sources: Sequence[Any] = [params] * n
        elif isinstance(params, (list, tuple)) and all(isinstance(q, PlantParams) for q in params):
            if len(params) != n:
                raise ValueError(f"env.params has {len(params)} entries for {n} plant states")
            sources = params
        else:  # no parameters on the env: keep each row's (the constructor's at first)
            sources = [self._sources[i] if i < len(self._sources) else self._default_params
                       for i in range(n)]  # fmt: skip
        self._set_params(sources)

    def _planned(self, params: Any, base: PlantParams) -> Any:
        """The parameters ``plan_on`` plans with, for one PlantParams or a list of them."""
        if self.config.plan_on == "nominal":
            return base
        if isinstance(params, (list, tuple)):
            return [self._planned(q, base) for q in params]
        if not isinstance(params, PlantParams):
            return params
        hit = self._plan_cache.get(id(params))
        if hit is not None and hit[0] is params and hit[1] is base:
            return hit[2]
        if self.config.plan_on == "coils":  # the base with the true coils
            planned = _with_groups(base, params, ("coils",))
        else:  # the truth with one group from the base
            planned = _with_groups(params, base, (self.config.plan_on.removeprefix("nominal_"),))
        if len(self._plan_cache) > 4096:  # one entry per episode's plant; keep it bounded
            self._plan_cache.clear()
        self._plan_cache[id(params)] = (params, base, planned)
        return planned

    def _set_params(self, sources: Sequence[Any]) -> None:
        n = len(sources)
        if self._ps.shape[0] != n:
            ps = np.empty((n, self._ps.shape[1]))
            for i, q in enumerate(sources):
                ps[i] = q.to_array()
            self._ps, self._sources = ps, list(sources)
            return
        for i, q in enumerate(sources):
            if q is not self._sources[i]:
                self._ps[i] = q.to_array()
                self._sources[i] = q

    def _act_batch(
        self, obs: np.ndarray, state: np.ndarray, starts: np.ndarray, out: np.ndarray
    ) -> None:
        if self._states is None:
            raise RuntimeError("call observe(env, info) after reset and each step")
        n = obs.shape[0]
        if self._states.shape[0] != n:
            raise ValueError(f"observe() gave {self._states.shape[0]} plant states for {n} rows")
        state[starts] = self._initial
        c = self.config
        reference = obs[:, self.layout.reference].astype(np.float64)
        reference_m = reference * self._ps[:, L.PC_X_CYL_MAX]
        change = reference - state[:, 1]
        change = np.where(np.isnan(change), 0.0, change)
        rate_m = np.zeros(n)
        if c.reference_model == "ramp":
            rate_m = minmod(change, state[:, 2]) * self._ps[:, L.PC_X_CYL_MAX]
        state[:, 1], state[:, 2] = reference, change
        first = state[:, 0].astype(np.int64)
        chosen = np.empty(n, dtype=np.int64)
        parallel = self.parallel and n > 1 and numba.get_num_threads() > 1
        choose = choose_parallel if parallel else choose_serial
        choose(
            self._states, self._ps, reference_m, rate_m, self._candidates, c.hold_periods,
            c.horizon, c.opening_weight, first, chosen,
        )  # fmt: skip
        state[:, 0] = chosen
        out[:, 0] = self._candidates[chosen]  # on the grid, inside [−1, 1]
