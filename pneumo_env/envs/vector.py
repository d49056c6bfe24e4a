"""Natively batched vector env: N actuators, one numba call and numpy bookkeeping per step."""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from pneumo_env.envs.actuator import PneumoActuatorEnv
from pneumo_env.envs.observation import privileged_constants, privileged_observation
from pneumo_env.physics import layout as L
from pneumo_env.physics.batch import step_batch_masked
from pneumo_env.plant import PlantError
from pneumo_env.reward import reward_terms


class PneumoActuatorVectorEnv(VectorEnv):
    """``num_envs`` copies of :class:`PneumoActuatorEnv` stepped together.

    Each sub-env is a real :class:`PneumoActuatorEnv` with its own ``np_random``; it does
    the episode set-up (``reset``: parameters, start position, reference, resistance
    measurement). Stepping is batched: all plants advance in one numba call
    (:func:`~pneumo_env.physics.batch.step_batch_masked`), and measurement, observation and
    reward are numpy expressions over the batch that repeat the single env's arithmetic
    operation for operation. The sensor noise of sub-env ``i`` is drawn from sub-env ``i``'s
    generator, so with the seeds ``seed + i`` (what ``reset(seed=seed)`` uses) sub-env ``i``
    reproduces ``gymnasium.make(ID)`` reset with ``seed + i`` bit for bit, resets included.

    Autoreset is ``NEXT_STEP`` (as Gymnasium's ``CartPoleVectorEnv``): the step after a
    sub-env's episode ends resets it, returning its first observation with reward 0 and the
    action ignored. Truncation after ``max_episode_steps`` steps is done here (the single env
    gets it from the registration's ``TimeLimit``).

    ``info`` follows Gymnasium's vector convention and equals what a ``SyncVectorEnv`` of
    single envs returns: the single env's keys (``state``, ``openings``, ``reward_terms``,
    ``duties``, ``episode_params``, ``time_s``), each an array over the sub-envs (nested
    dicts of arrays for the dict-valued keys), with a boolean ``_key`` mask beside each key.
    Every sub-env reports every key, so the masks are all true (one shared read-only array).
    A sub-env that autoresets reports its reset info (zero openings, terms and duties).

    Args:
        num_envs: number of sub-envs.
        max_episode_steps: truncation length [steps].
        render_mode: ``None`` or ``"rgb_array"`` (``render()`` returns one frame per sub-env).
        **env_kwargs: keyword arguments of :class:`PneumoActuatorEnv` (unknown ones raise).
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": ["rgb_array"]}

    def __init__(
        self,
        num_envs: int = 1,
        *,
        max_episode_steps: int = 500,
        render_mode: str | None = None,
        **env_kwargs: Any,
    ) -> None:
        if not (isinstance(num_envs, int) and num_envs >= 1):
            raise ValueError(f"num_envs={num_envs!r} must be an int >= 1")
        if not (isinstance(max_episode_steps, int) and max_episode_steps >= 1):
            raise ValueError(f"max_episode_steps={max_episode_steps!r} must be an int >= 1")
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode={render_mode!r} must be None or 'rgb_array'")
        self.envs = [
            PneumoActuatorEnv(render_mode=render_mode, **env_kwargs) for _ in range(num_envs)
        ]
        env = self.envs[0]
        self.num_envs = num_envs
        self.max_episode_steps = max_episode_steps
        self.render_mode = render_mode
        self.single_action_space = env.action_space
        self.single_observation_space = env.observation_space
        self.action_space = batch_space(self.single_action_space, num_envs)
        self.observation_space = batch_space(self.single_observation_space, num_envs)

        n, a, h = num_envs, env.action_space.shape[0], env.history
        self._n_act, self._history = a, h
        self._signed = env.action_mode == "signed"
        self._act_low = env.action_space.low.astype(np.float64)
        self._act_high = env.action_space.high.astype(np.float64)
        self._obs_low, self._obs_high = env._obs_low, env._obs_high
        self._stroke, self._period = env._stroke, env._period
        self._quantization = env.quantization_step
        self._weights = env.weights
        self._privileged = privileged_constants(env.base_params) if env.privileged else None
        self._include_resistance = env.include_coil_resistance

        self._ys = np.zeros((n, L.N_STATE))
        self._ps = np.zeros((n, L.N_PARAMS))
        self._duty = np.zeros((n, 2))
        self._counts = np.zeros((n, 2), dtype=np.int64)
        self._steps = np.zeros(n, dtype=np.int64)
        self._prev_done = np.zeros(n, dtype=np.bool_)
        self._rows = np.arange(n)
        self._refs = np.zeros((n, 1))  # references padded with their last value
        self._noise_std = np.zeros(n)
        self._measured = np.zeros(n)
        self._resistance = np.zeros((n, 2))
        self._prev_action = np.zeros((n, a))
        self._pos_hist = np.zeros((n, h))
        self._act_hist = np.zeros((n, h, a))
        self._obs_buf = np.zeros(self.observation_space.shape)
        self._episode_params: dict[str, np.ndarray] = {}
        self._mask = np.ones(n, dtype=np.bool_)
        self._mask.flags.writeable = False

    # ------------------------------------------------------------------- reset
    def reset(
        self, *, seed: int | list[int | None] | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """Reset every sub-env; an int seed gives sub-env ``i`` the seed ``seed + i``."""
        if seed is None or isinstance(seed, (int, np.integer)):
            seeds = [None if seed is None else int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"{len(seeds)} seeds for {self.num_envs} envs")
        super().reset(seed=int(seed) if isinstance(seed, (int, np.integer)) else None)
        obs = np.empty(self.observation_space.shape, np.float32)
        for i in range(self.num_envs):
            obs[i] = self._reset_one(i, seeds[i], options)
        self._steps[:] = 0
        self._prev_done[:] = False
        self._counts[:] = 0
        self._duty[:] = 0.0
        return obs, self._info(*np.zeros((3, self.num_envs)))

    def _reset_one(self, i: int, seed: int | None = None, options: Any = None) -> np.ndarray:
        """Reset sub-env ``i`` and copy its episode into the batch arrays."""
        env = self.envs[i]
        obs, _ = env.reset(seed=seed, options=options)
        self._ys[i] = env._state
        self._ps[i] = env._p
        ref = env._reference
        if ref.size > self._refs.shape[1]:
            wide = np.empty((self.num_envs, ref.size))
            wide[:, : self._refs.shape[1]] = self._refs
            wide[:, self._refs.shape[1] :] = self._refs[:, -1:]
            self._refs = wide
        self._refs[i, : ref.size] = ref
        self._refs[i, ref.size :] = ref[-1]
        self._noise_std[i] = env._noise_std
        self._measured[i] = env._measured
        self._resistance[i] = env._measured_resistance
        self._prev_action[i] = 0.0
        self._pos_hist[i] = env._pos_hist
        self._act_hist[i] = 0.0
        for key, value in env._episode_params.items():
            if key not in self._episode_params:
                self._episode_params[key] = np.zeros(self.num_envs, dtype=type(value))
            self._episode_params[key][i] = value
        return obs

    # -------------------------------------------------------------------- step
    def step(
        self, actions: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        n = self.num_envs
        active = ~self._prev_done
        all_active = bool(active.all())
        act = self._clip_actions(actions, active, all_active)
        status = step_batch_masked(self._ys, self._ps, self._duty, self._counts, active)
        if status != 0:
            raise PlantError(f"integrator failed with status {status} in the batch")
        self._steps[active] += 1
        k = self._steps
        if self._history:
            self._shift_history(active, all_active)
        position = self._ys[:, L.X_CYL] / self._stroke
        measured = self._measure(position, active)
        ref = self._refs[self._rows, np.minimum(k, self._refs.shape[1] - 1)]
        n_open = self._counts[:, 0] + self._counts[:, 1]
        terms = reward_terms(
            self._weights, ref - position, n_open, self._duty[:, 0] + self._duty[:, 1]
        )
        rewards = -(terms["tracking_error"] + terms["valve_openings"] + terms["duty"])
        if all_active:
            self._prev_action[:] = act
            self._measured = measured
        else:
            self._prev_action[active] = act[active]
            self._measured = np.where(active, measured, self._measured)
        obs = self._observe(ref)
        if not all_active:
            done = ~active
            rewards[done] = 0.0
            for name in terms:
                terms[name][done] = 0.0
            for i in np.flatnonzero(done):
                obs[i] = self._reset_one(i)
                k[i] = 0
        if self.render_mode is not None:
            self._log(active)
        terminated = np.zeros(n, dtype=np.bool_)
        truncated = active & (k >= self.max_episode_steps)
        self._prev_done = terminated | truncated
        return obs, rewards, terminated, truncated, self._info(*terms.values())

    def _clip_actions(self, actions: Any, active: np.ndarray, all_active: bool) -> np.ndarray:
        """Validate and clip the actions; fill the duties (0 for resetting sub-envs)."""
        a = np.asarray(actions, dtype=np.float64).reshape(self.num_envs, -1)
        if a.shape[1] != self._n_act:
            raise ValueError(f"actions of shape {np.shape(actions)} != {self.action_space.shape}")
        if np.isnan(a if all_active else a[active]).any():
            raise ValueError(f"actions={actions!r} contain NaN")
        a = np.minimum(np.maximum(a, self._act_low), self._act_high)
        if self._signed:
            u = a[:, 0]
            self._duty[:, 0] = np.where(u > 0.0, u, 0.0)
            self._duty[:, 1] = np.where(u < 0.0, -u, 0.0)
        else:
            self._duty[:] = a
        if not all_active:
            self._duty[~active] = 0.0
        return a

    def _shift_history(self, active: np.ndarray, all_active: bool) -> None:
        rows = slice(None) if all_active else np.flatnonzero(active)
        self._pos_hist[rows, 1:] = self._pos_hist[rows, :-1].copy()
        self._pos_hist[rows, 0] = self._measured[rows]
        self._act_hist[rows, 1:] = self._act_hist[rows, :-1].copy()
        self._act_hist[rows, 0] = self._prev_action[rows]

    def _measure(self, position: np.ndarray, active: np.ndarray) -> np.ndarray:
        """The sensor readings, drawing each sub-env's noise from its own generator."""
        x = position.copy()
        for i in np.flatnonzero(active & (self._noise_std > 0.0)):
            x[i] = x[i] + self._noise_std[i] * self.envs[i].np_random.standard_normal()
        q = self._quantization
        if q > 0.0:
            x = q * np.round(x / q) + 0.0  # + 0.0: -0.0 -> 0.0, as q * round() gives
        return x

    def _observe(self, ref: np.ndarray) -> np.ndarray:
        buf, a, h = self._obs_buf, self._n_act, self._history
        buf[:, 0] = self._measured
        buf[:, 1] = ref
        buf[:, 2] = ref - self._measured
        buf[:, 3 : 3 + a] = self._prev_action
        j = 3 + a
        if self._include_resistance:
            buf[:, j : j + 2] = self._resistance
            j += 2
        if h:
            buf[:, j : j + h] = self._pos_hist
            buf[:, j + h : j + h + h * a] = self._act_hist.reshape(self.num_envs, h * a)
            j += h + h * a
        if self._privileged is not None:
            for col in privileged_observation(self._ys.T, self._privileged):
                buf[:, j] = col
                j += 1
        np.maximum(buf, self._obs_low, out=buf)
        np.minimum(buf, self._obs_high, out=buf)
        return buf.astype(np.float32)

    # -------------------------------------------------------------------- info
    def _info(self, *terms: np.ndarray) -> dict[str, Any]:
        """Info in Gymnasium's vector convention (arrays and ``_key`` masks)."""
        ys, counts, duty, mask = self._ys.copy(), self._counts.copy(), self._duty, self._mask
        return {
            "state": _masked({name: ys[:, j] for j, name in enumerate(L.STATE_NAMES)}, mask),
            "openings": _masked({"supply": counts[:, 0], "exhaust": counts[:, 1]}, mask),
            "reward_terms": _masked(
                dict(zip(("tracking_error", "valve_openings", "duty"), terms, strict=True)), mask
            ),
            "duties": _masked({"supply": duty[:, 0].copy(), "exhaust": duty[:, 1].copy()}, mask),
            "episode_params": _masked(
                {key: v.copy() for key, v in self._episode_params.items()}, mask
            ),
            "time_s": self._steps * self._period,
            "_state": mask,
            "_openings": mask,
            "_reward_terms": mask,
            "_duties": mask,
            "_episode_params": mask,
            "_time_s": mask,
        }

    # ------------------------------------------------------------------ render
    def _log(self, active: np.ndarray) -> None:
        """Append this step to the stepped sub-envs' render logs."""
        for i in np.flatnonzero(active):
            env, y = self.envs[i], self._ys[i]
            env._k = int(self._steps[i])
            env._state = y.copy()
            env._log(y.tolist(), float(self._duty[i, 0]), float(self._duty[i, 1]))

    def render(self) -> tuple[np.ndarray, ...] | None:
        """One RGB frame per sub-env (``render_mode="rgb_array"``)."""
        if self.render_mode is None:
            return None
        return tuple(env.render() for env in self.envs)

    def close_extras(self, **kwargs: Any) -> None:
        for env in self.envs:
            env.close()


def _masked(values: dict[str, np.ndarray], mask: np.ndarray) -> dict[str, np.ndarray]:
    """A nested info dict with the ``_key`` mask beside each key."""
    values.update({f"_{key}": mask for key in list(values)})
    return values
