"""The episode engine: N actuator episodes in flat arrays, one batched step for all of them.

:class:`EpisodeEngine` owns everything an episode has — plant states and parameters, the
references, each episode's random generator, step counters, the sensor reading, the action
and position histories — as arrays over N episodes. :class:`~pneumo_env.envs.actuator.
PneumoActuatorEnv` is its N = 1 face and :class:`~pneumo_env.envs.vector.
PneumoActuatorVectorEnv` its N face; neither reaches into the other. One step is three
calls: :func:`~pneumo_env.envs.kernels.actions_to_duties`, the plant batch step
(:mod:`pneumo_env.physics.batch`) and :func:`~pneumo_env.envs.kernels.finish_step`
(measurement, reward, observation).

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

    def __init__(self, num_envs: int, options: EnvOptions) -> None:
        self.num_envs = n = num_envs
        self.options = o = options
        self.base_params: PlantParams = o.params
        a = o.action_dim
        if o.action_mode == "signed":
            self.action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)
        else:
            self.action_space = spaces.Box(0.0, 1.0, (2,), np.float32)
        self.layout = ObservationLayout(a, o.include_coil_resistance, o.history, o.privileged)
        low, high = self.layout.bounds(self.action_space.low, self.action_space.high)
        self.observation_space = spaces.Box(low, high, dtype=np.float32)
        self._obs_low, self._obs_high = low.astype(np.float64), high.astype(np.float64)
        self._act_low = self.action_space.low.astype(np.float64)
        self._act_high = self.action_space.high.astype(np.float64)
        self._off = self.layout.offsets()
        self._priv = privileged_constants(self.base_params)
        self.period_s = self.base_params.period_s
        self.stroke_m = self.base_params.cylinder.stroke_m
        w = o.weights
        cfg = np.zeros(K.N_CFG)
        cfg[K.C_STROKE] = self.stroke_m
        cfg[K.C_QUANTIZATION] = o.quantization_step
        cfg[K.C_W_ERROR] = w.error_weight
        cfg[K.C_W_OPENING] = w.opening_weight
        cfg[K.C_W_DUTY] = w.duty_weight
        cfg[K.C_SQUARED] = 1.0 if w.squared_error else 0.0
        cfg[K.C_SIGNED] = 1.0 if o.action_mode == "signed" else 0.0
        self._cfg = cfg
        self._nominal_p = self.base_params.to_array()

        h = o.history
        self.rngs: list[np.random.Generator | None] = [None] * n
        self.params: list[PlantParams] = [self.base_params] * n
        self.episode_params: list[dict[str, Any]] = [{} for _ in range(n)]
        self.ys = np.zeros((n, L.N_STATE))
        self.ps = np.tile(self._nominal_p, (n, 1))
        self.refs = np.zeros((n, 1))
        self.k = np.zeros(n, dtype=np.int64)
        self.noise_std = np.zeros(n)
        self.measured = np.zeros(n)
        self.resistance = np.zeros((n, 2))
        self.prev_action = np.zeros((n, a))
        self.pos_hist = np.zeros((n, h))
        self.act_hist = np.zeros((n, h, a))
        self.clipped = np.zeros((n, a))
        self.duties = np.zeros((n, 2))
        self.counts = np.zeros((n, 2), dtype=np.int64)
        self.rewards = np.zeros(n)
        self.terms = np.zeros((n, len(REWARD_TERMS)))
        self.obs = np.zeros((n, self.layout.size), np.float32)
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
        params, noise = o.randomization.sample(rng, self.base_params)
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
        self.episode_params[i] = episode_summary(params, self.noise_std[i])
        self.k[i] = 0
        z = rng.standard_normal() if self.noise_std[i] > 0.0 else 0.0
        self.measured[i] = K.measure(
            self.ys[i, L.X_CYL] / self.stroke_m, self.noise_std[i], z, o.quantization_step
        )
        self.prev_action[i] = 0.0
        self.pos_hist[i] = self.measured[i]
        self.act_hist[i] = 0.0
        self.duties[i] = 0.0
        self.counts[i] = 0
        self.rewards[i] = 0.0
        self.terms[i] = 0.0
        self.reset_done[i] = True
        K.write_observation(
            i, self.ys, self.refs, self.k, self.measured, self.prev_action, self.resistance,
            self.pos_hist, self.act_hist, self._priv, self._off, self._obs_low,
            self._obs_high, self.obs,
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
        bad = K.actions_to_duties(
            actions, self._cfg, active, self._act_low, self._act_high, self.clipped, self.duties
        )
        if bad >= 0:
            raise ValueError(f"action {actions[bad].tolist()} of sub-env {bad} contains NaN")
        status = step_batch_masked(self.ys, self.ps, self.duties, self.counts, active)
        if status != 0:
            raise PlantError(f"integrator failed with status {status} in the batch")
        z = np.zeros(self.num_envs)
        noise, rngs = self.noise_std, self.rngs
        for i in range(self.num_envs):
            if noise[i] > 0.0 and active[i]:
                z[i] = rngs[i].standard_normal()
        obs = np.empty_like(self.obs)
        K.finish_step(
            self.ys, active, self.clipped, self.duties, self.counts, z, self.noise_std,
            self.refs, self.k, self.measured, self.prev_action, self.resistance,
            self.pos_hist, self.act_hist, self._cfg, self._priv, self._off, self._obs_low,
            self._obs_high, obs, self.rewards, self.terms,
        )  # fmt: skip
        self.obs = obs
        return obs

    def reference_now(self, i: int) -> float:
        """The reference episode ``i`` shows now [fraction of stroke]."""
        return float(self.refs[i, min(self.k[i], self.refs.shape[1] - 1)])
