"""Natively batched vector env: N actuators stepped by one numba ``step_batch`` call."""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from pneumo_env.envs.actuator import PneumoActuatorEnv
from pneumo_env.physics import layout as L
from pneumo_env.physics.integrator import step_batch
from pneumo_env.plant import PlantError
from pneumo_env.reward import REWARD_TERMS


class PneumoActuatorVectorEnv(VectorEnv):
    """``num_envs`` copies of :class:`PneumoActuatorEnv` whose plants step in one numba call.

    Each sub-env is a real :class:`PneumoActuatorEnv` with its own ``np_random``: episode
    set-up, measurement, observation and reward are the single env's code, only the physics
    of all sub-envs runs in one :func:`~pneumo_env.physics.integrator.step_batch` call. With
    the seeds ``seed + i`` (what ``reset(seed=seed)`` uses) sub-env ``i`` reproduces the
    single env ``gymnasium.make(ID)`` reset with ``seed + i`` step for step, resets included.

    Autoreset is ``NEXT_STEP`` (as Gymnasium's ``CartPoleVectorEnv``): the step after a
    sub-env's episode ends resets it, returning its first observation with reward 0 and the
    action ignored. Truncation after ``max_episode_steps`` steps is done here (the single env
    gets it from the registration's ``TimeLimit``).

    ``info`` holds arrays over the sub-envs: ``state`` (by STATE_NAMES), ``openings``
    (``supply``, ``exhaust``), ``reward_terms`` and ``episode_params`` (at reset).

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
        self.num_envs = num_envs
        self.max_episode_steps = max_episode_steps
        self.render_mode = render_mode
        self.single_action_space = self.envs[0].action_space
        self.single_observation_space = self.envs[0].observation_space
        self.action_space = batch_space(self.single_action_space, num_envs)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self._ys = np.zeros((num_envs, L.N_STATE))
        self._ps = np.zeros((num_envs, L.N_PARAMS))
        self._duty = np.zeros((num_envs, 2))
        self._counts = np.zeros((num_envs, 2), dtype=np.int64)
        self._steps = np.zeros(num_envs, dtype=np.int64)
        self._prev_done = np.zeros(num_envs, dtype=np.bool_)
        self._obs = np.zeros(self.observation_space.shape, dtype=np.float32)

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
        for i, env in enumerate(self.envs):
            self._obs[i], _ = env.reset(seed=seeds[i], options=options)
            self._ps[i] = env._p
        self._steps[:] = 0
        self._prev_done[:] = False
        info = self._arrays_info(np.zeros(self.num_envs, bool))
        info["episode_params"] = self._episode_params()
        return self._obs.copy(), info

    def step(
        self, actions: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        actions = np.asarray(actions)
        rewards = np.zeros(self.num_envs)
        terms = {name: np.zeros(self.num_envs) for name in REWARD_TERMS}
        acts: list[Any] = [None] * self.num_envs
        active = ~self._prev_done
        for i in np.flatnonzero(active):
            env = self.envs[i]  # validates and clips exactly as the single env does
            acts[i], self._duty[i, 0], self._duty[i, 1] = env._duties(actions[i])
            self._ys[i] = env._state
        idx = np.flatnonzero(active)
        if idx.size == self.num_envs:  # the common case: step the arrays in place
            status = step_batch(self._ys, self._ps, self._duty, self._counts)
        else:
            ys, counts = self._ys[idx], np.zeros((idx.size, 2), np.int64)
            status = step_batch(ys, self._ps[idx], self._duty[idx], counts) if idx.size else 0
            self._ys[idx], self._counts[idx] = ys, counts
            self._counts[~active] = 0
        if status != 0:
            raise PlantError(f"integrator failed with status {status} in the batch")
        for i, env in enumerate(self.envs):
            if active[i]:
                env._state[:] = self._ys[i]
                env._counts[:] = self._counts[i]
                self._obs[i], rewards[i], t = env._finish_step(
                    acts[i], self._duty[i, 0], self._duty[i, 1], self._counts[i]
                )
                for name in REWARD_TERMS:
                    terms[name][i] = t[name]
                self._steps[i] += 1
            else:
                self._obs[i], _ = env.reset()
                self._ps[i] = env._p
                self._ys[i] = env._state
                self._steps[i] = 0
        terminated = np.zeros(self.num_envs, dtype=np.bool_)
        truncated = active & (self._steps >= self.max_episode_steps)
        self._prev_done = terminated | truncated
        info = self._arrays_info(active)
        info["reward_terms"] = terms
        return self._obs.copy(), rewards, terminated, truncated, info

    def _arrays_info(self, active: np.ndarray) -> dict[str, Any]:
        states = np.array([env._state for env in self.envs])
        return {
            "state": {name: states[:, k] for k, name in enumerate(L.STATE_NAMES)},
            "openings": {
                "supply": np.where(active, self._counts[:, 0], 0),
                "exhaust": np.where(active, self._counts[:, 1], 0),
            },
        }

    def _episode_params(self) -> dict[str, np.ndarray]:
        rows = [env._episode_params for env in self.envs]
        return {key: np.array([r[key] for r in rows]) for key in rows[0]}

    def render(self) -> tuple[np.ndarray, ...] | None:
        """One RGB frame per sub-env (``render_mode="rgb_array"``)."""
        if self.render_mode is None:
            return None
        return tuple(env.render() for env in self.envs)

    def close_extras(self, **kwargs: Any) -> None:
        for env in self.envs:
            env.close()
