"""The episode engine: N actuator episodes in flat arrays, one batched step for all of them.

:class:`EpisodeEngine` owns everything an episode has — plant states and parameters, the
references, each episode's random generator, step counters, the sensor reading, the action
and position histories — as arrays over N episodes. :class:`~pneumo_env.envs.actuator.
PneumoActuatorEnv` is its N = 1 face and :class:`~pneumo_env.envs.vector.
PneumoActuatorVectorEnv` its N face; neither reaches into the other. One step is one numba
call, :func:`~pneumo_env.envs.kernels.engine_step`: actions to duties, the plant step,
measurement, reward and observation of every episode.

Random draws, in order, from episode ``i``'s generator: at reset the randomised parameters
(:meth:`~pneumo_env.randomization.RandomizationConfig.sample`), the start position, the
reference, the coil-resistance measurement noise (2 normals) and the first sensor reading's
noise; at every step one normal for the sensor noise (only if the episode has sensor noise).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces

from pneumo_env.envs import kernels as K
from pneumo_env.envs.observation import ObservationLayout, privileged_constants
from pneumo_env.envs.options import EnvOptions
from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.physics.batch import step_batch_masked
from pneumo_env.plant import PlantError, rest_state
from pneumo_env.randomization import episode_summary
from pneumo_env.reward import REWARD_TERMS

RESISTANCE_MEASUREMENT_STD = 0.01
"""Relative std of the ECU's coil-resistance measurement (Ohm's law at an end stop, 5.2)."""
RESET_OPTIONS = ("initial_position", "reference")


class EpisodeEngine:
    """N episodes of the actuator env, stepped together.

    Args:
        num_envs: number of episodes N.
        options: the env options (shared by all episodes).
    """

    def __init__(self, num_envs: int, options: EnvOptions, threads: int | None = 1) -> None:
        self.num_envs = n = num_envs
        self.threads = threads
        """Threads of the plant step (1: the fused serial kernel; None: every core, see
        :func:`pneumo_env.physics.batch.get_batch_threads`). Results do not depend on it."""
        self.options = o = options
        self.base_params: PlantParams = o.params
        a = o.action_dim
        if o.action_mode == "signed":
            self.action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)
        else:
            self.action_space = spaces.Box(0.0, 1.0, (2,), np.float32)
        self.layout = ObservationLayout(
            a,
            o.include_coil_resistance,
            o.history,
            o.privileged,
            o.reference_history,
            o.include_supply_pressure,
            o.identification_window > 0,
        )
        low, high = self.layout.bounds(self.action_space.low, self.action_space.high)
        self.observation_space = spaces.Box(low, high, dtype=np.float32)
        self.period_s = self.base_params.period_s
        self.stroke_m = self.base_params.cylinder.stroke_m
        w = o.weights
        act_low, act_high = self.action_space.low, self.action_space.high
        d, a = self.layout.size, o.action_dim
        cfg = np.zeros(K.N_CFG_FIXED + 2 * d + 2 * a)
        cfg[K.C_STROKE] = self.stroke_m
        cfg[K.C_QUANTIZATION] = o.quantization_step
        cfg[K.C_W_ERROR] = w.error_weight
        cfg[K.C_W_OPENING] = w.opening_weight
        cfg[K.C_W_DUTY] = w.duty_weight
        cfg[K.C_SQUARED] = 1.0 if w.squared_error else 0.0
        cfg[K.C_SIGNED] = 1.0 if o.action_mode == "signed" else 0.0
        cfg[K.C_PRIVILEGED : K.C_PRIVILEGED + 8] = privileged_constants(self.base_params)
        if o.identification_window > 0:
            cfg[K.C_IDENT_DECAY] = 1.0 - 1.0 / o.identification_window
        starts = K.N_CFG_FIXED + np.array([0, d, 2 * d, 2 * d + a])
        for start, values in zip(starts, (low, high, act_low, act_high), strict=True):
            cfg[start : start + values.size] = values
        self._cfg = cfg
        self._off = np.concatenate([self.layout.offsets(), starts]).astype(np.int64)
        assert self._off.size == K.N_OFF
        self._nominal_p = self.base_params.to_array()

        h = o.history
        self.rngs: list[np.random.Generator | None] = [None] * n
        self.params: list[PlantParams] = [self.base_params] * n
        self.episode_params: list[dict[str, Any]] = [{} for _ in range(n)]
        self.ys = np.zeros((n, L.N_STATE))
        self.ps = np.tile(self._nominal_p, (n, 1))
        self.refs = np.zeros((n, 1))
        self._ep = np.zeros((n, K.N_EP))
        self._ints = np.zeros((n, K.N_INT), dtype=np.int64)
        self._hist = np.zeros((n, a + h + h * a))
        self._clipped = np.zeros((n, a))
        self._z = np.zeros(n)
        self._bad = np.zeros(1, dtype=np.int64)
        self._noisy: list[int] = []
        # Named views into the packed arrays (they never move).
        ep = self._ep
        self.noise_std = ep[:, K.EP_NOISE_STD]
        self.measured = ep[:, K.EP_MEASURED]
        self.resistance = ep[:, K.EP_RESISTANCE : K.EP_RESISTANCE + 2]
        self.rewards = ep[:, K.EP_REWARD]
        self.terms = ep[:, K.EP_TERMS : K.EP_TERMS + len(REWARD_TERMS)]
        self.duties = ep[:, K.EP_DUTY : K.EP_DUTY + 2]
        self.k = self._ints[:, K.I_STEP]
        self.counts = self._ints[:, K.I_OPENINGS : K.I_OPENINGS + 2]
        self.obs = np.zeros((n, d), np.float32)
        self.reset_done = np.zeros(n, dtype=np.bool_)
        """True for the episodes that have been reset at least once."""

    # ------------------------------------------------------------------- reset
    def reset_episode(
        self, i: int, rng: np.random.Generator, options: dict[str, Any] | None = None
    ) -> None:
        """Start episode ``i`` with generator ``rng``: parameters, start, reference, sensor.

        Raises:
            ValueError: an unknown reset option or an invalid value.
        """
        o = self.options
        opts = dict(options or {})
        unknown = set(opts) - set(RESET_OPTIONS)
        if unknown:
            raise ValueError(f"unknown reset option(s) {sorted(unknown)}; valid: {RESET_OPTIONS}")
        self.rngs[i] = rng
        params, noise, verdict = o.randomization.sample_with_feasibility(rng, self.base_params)
        self.params[i] = params
        self.ps[i] = self._nominal_p if params is self.base_params else params.to_array()
        self.noise_std[i] = o.sensor_noise_std if noise is None else float(noise)
        x0 = rng.uniform(*o.initial_position)
        if opts.get("initial_position") is not None:
            x0 = float(opts["initial_position"])
            if not 0.0 <= x0 <= 1.0:
                raise ValueError(f"reset option initial_position={x0!r} is outside [0, 1]")
        if opts.get("reference") is not None:
            ref = np.asarray(opts["reference"], dtype=np.float64).ravel()
            if ref.size == 0 or not np.all((ref >= 0.0) & (ref <= 1.0)):
                raise ValueError("reset option 'reference' must be a non-empty array in [0, 1]")
        else:
            ref = o.reference.generate(rng, o.episode_steps + 1, self.period_s)
        self._store_reference(i, np.clip(ref, 0.0, 1.0))
        self.ys[i] = rest_state(params, x0 * self.stroke_m)
        b = self.base_params
        true_ratio = np.array(
            [
                params.supply.coil_resistance_at_temperature_ohm / b.supply.coil_resistance_ohm,
                params.exhaust.coil_resistance_at_temperature_ohm / b.exhaust.coil_resistance_ohm,
            ]
        )
        self.resistance[i] = true_ratio * (
            1.0 + RESISTANCE_MEASUREMENT_STD * rng.standard_normal(2)
        )
        # The supply-pressure reading is exact and draws nothing, so the generator's stream
        # (and every episode without the option) is unchanged by it.
        self._ep[i, K.EP_SUPPLY] = (params.supply_pressure_pa - b.atmospheric_pressure_pa) / (
            b.supply_pressure_pa - b.atmospheric_pressure_pa
        )
        self.episode_params[i] = episode_summary(params, self.noise_std[i], verdict)
        self._ep[i, K.EP_IDENT : K.EP_IDENT + K.N_IDENT_STATE] = 0.0  # the filter restarts
        self.k[i] = 0
        z = rng.standard_normal() if self.noise_std[i] > 0.0 else 0.0
        self.measured[i] = K.measure(
            self.ys[i, L.X_CYL] / self.stroke_m, self.noise_std[i], z, o.quantization_step
        )
        a = o.action_dim
        self._hist[i, :a] = 0.0  # previous action
        self._hist[i, a : a + o.history] = self.measured[i]
        self._hist[i, a + o.history :] = 0.0
        K.idle_row(i, self._ep, self._ints)
        self._noisy = [j for j in range(self.num_envs) if self.noise_std[j] > 0.0]
        self.reset_done[i] = True
        K.write_observation(
            i, self.ys, self.refs, self._ep, self._ints, self._hist, self._cfg, self._off,
            self.obs,
        )  # fmt: skip

    def _store_reference(self, i: int, ref: np.ndarray) -> None:
        """Row ``i`` of the reference matrix; shorter rows are padded with their last value."""
        width = self.refs.shape[1]
        if self.num_envs == 1:
            self.refs = ref.reshape(1, -1).copy()
            return
        if ref.size > width:
            wide = np.empty((self.num_envs, ref.size))
            wide[:, :width] = self.refs
            wide[:, width:] = self.refs[:, -1:]
            self.refs = wide
            width = ref.size
        self.refs[i, : ref.size] = ref
        self.refs[i, ref.size :] = ref[-1]

    # -------------------------------------------------------------------- step
    def step(self, actions: np.ndarray, active: np.ndarray) -> np.ndarray:
        """Advance the ``active`` episodes one PWM period; returns the new observations.

        Args:
            actions: float64 (N, action_dim), already shape-checked by the caller.
            active: bool (N,); inactive rows are left alone (zero reward).

        Raises:
            ValueError: an active row's action is NaN (the message names the row).
            PlantError: the integration of an episode failed.
        """
        z = self._z
        rngs = self.rngs
        for i in self._noisy:
            if active[i]:
                z[i] = rngs[i].standard_normal()
        obs = np.empty_like(self.obs)
        threads = self.threads if self.num_envs > 1 else 1
        if threads == 1:  # one fused call: actions, plants, measurement, reward, observation
            status = K.engine_step(
                self.ys, self.ps, self.refs, actions, self._clipped, z, active, self._ep,
                self._ints, self._hist, self._cfg, self._off, obs, self._bad,
            )  # fmt: skip
        else:  # the plants in parallel threads (physics.batch), the rest around it
            status = self._threaded_step(actions, z, active, obs, threads)
        if status != 0:
            i = int(self._bad[0])
            if status == K.STATUS_NAN_ACTION:
                raise ValueError(f"action {actions[i].tolist()} of sub-env {i} contains NaN")
            raise PlantError(
                f"integrator failed with status {-status} in sub-env {i} at step "
                f"{int(self.k[i])} (duties {self.duties[i].tolist()})"
            )
        self.obs = obs
        return obs

    def _threaded_step(
        self, actions: np.ndarray, z: np.ndarray, active: np.ndarray, obs: np.ndarray,
        threads: int | None,
    ) -> int:  # fmt: skip
        """:func:`kernels.engine_step` with the plant step of :mod:`pneumo_env.physics.batch`
        (prange over plants); bit for bit the same numbers."""
        if not K.prepare(actions, self._clipped, active, self._ep, self._ints, self._cfg,
                         self._off, self._bad):  # fmt: skip
            return K.STATUS_NAN_ACTION
        duties = np.empty((self.num_envs, 2))
        K.copy_duties(self._ep, duties)
        counts = np.zeros((self.num_envs, 2), dtype=np.int64)
        status = np.zeros(self.num_envs, dtype=np.int64)
        step_batch_masked(self.ys, self.ps, duties, counts, active, status, threads)
        self.counts[:] = counts
        failed = np.flatnonzero(status)
        if failed.size:
            self._bad[0] = failed[0]
            return -int(status[failed[0]])
        K.finish(self.ys, self.refs, self._clipped, z, active, self._ep, self._ints, self._hist,
                 self._cfg, self._off, obs)  # fmt: skip
        return 0

    def ep_row(self, i: int) -> list[float]:
        """Episode ``i``'s scalars as floats, indexed by the ``kernels.EP_*`` columns."""
        return self._ep[i].tolist()

    def ints_row(self, i: int) -> list[int]:
        """Episode ``i``'s step counter and openings, indexed by the ``kernels.I_*`` columns."""
        return self._ints[i].tolist()

    def reference_now(self, i: int) -> float:
        """The reference episode ``i`` shows now [fraction of stroke]."""
        return float(self.refs[i, min(self.k[i], self.refs.shape[1] - 1)])
