"""SB3's ``VecEnv`` over the natively batched vector env: N plants per step in one numba call.

SB3 cannot take a Gymnasium ``VectorEnv``. :class:`NativeVecEnv` adapts
:class:`~pneumo_env.envs.vector.PneumoActuatorVectorEnv` (made with ``SAME_STEP`` autoreset,
which is SB3's convention: the step that ends an episode returns the next episode's first
observation) to SB3's ``VecEnv`` API, so PPO/SAC collect their rollouts from one batched env
instead of ``DummyVecEnv``'s N Python envs.

Equivalence: with ``seed(s)`` sub-env ``i`` is reset with seed ``s + i`` (as ``DummyVecEnv``
after ``seed(s)``), and the native vector env reproduces ``gymnasium.make`` per sub-env bit
for bit, so the observations, rewards and dones equal those of ``DummyVecEnv`` of
``gym.make(ID)`` envs (``tests/agents/test_vec_env.py``).

The ``infos`` are SB3's minimum, built cheaply: ``TimeLimit.truncated`` and, at an episode's
end, ``terminal_observation`` (wrap in ``VecMonitor`` for the ``episode`` statistics). The
full info arrays of the last step (Gymnasium's vector layout) are in :attr:`last_info`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvIndices

import pneumo_env  # noqa: F401  (registers the IDs)


class NativeVecEnv(VecEnv):
    """SB3 ``VecEnv`` of ``num_envs`` sub-envs of a registered ID, stepped in one batch.

    Args:
        env_id: a registered pneumo-env ID (its time limit becomes the truncation length).
        num_envs: number of sub-envs.
        env_kwargs: keyword arguments of the env (as for ``gymnasium.make``); ``threads``
            (the plant step's threads) defaults to 1 here: the learner shares the process,
            and on this 2-core machine one thread gave PPO 1.30x DummyVecEnv's rollout speed
            where two gave 0.77x (``benchmarks/bench_training.py``).
    """

    def __init__(self, env_id: str, num_envs: int, env_kwargs: dict[str, Any] | None = None):
        kwargs = {"threads": 1, **(env_kwargs or {})}
        self.venv = gym.make_vec(
            env_id, num_envs=num_envs, autoreset_mode=AutoresetMode.SAME_STEP, **kwargs
        ).unwrapped
        self.render_mode = None
        super().__init__(
            num_envs, self.venv.single_observation_space, self.venv.single_action_space
        )
        self.last_info: dict[str, Any] = {}
        self._actions: np.ndarray | None = None

    def reset(self) -> np.ndarray:
        seeds = self._seeds if any(s is not None for s in self._seeds) else None
        if seeds is not None and any(s is None for s in seeds):
            raise ValueError(f"NativeVecEnv: seed every sub-env or none, got {seeds}")
        options = self._options[0] if self._options and self._options[0] else None
        obs, self.last_info = self.venv.reset(seed=seeds, options=options)
        self.reset_infos = [{} for _ in range(self.num_envs)]
        self._reset_seeds()
        self._reset_options()
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions).reshape(self.venv.action_space.shape)

    def step_wait(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[dict[str, Any]]]:
        obs, rewards, terminated, truncated, info = self.venv.step(self._actions)
        dones = terminated | truncated
        infos: list[dict[str, Any]] = [
            {"TimeLimit.truncated": bool(t and not d)}
            for t, d in zip(truncated.tolist(), terminated.tolist(), strict=True)
        ]
        if dones.any():
            final = info["final_obs"]
            for i in np.flatnonzero(dones):
                infos[i]["terminal_observation"] = final[i]
        self.last_info = info
        return obs, rewards.astype(np.float32), dones, infos

    def close(self) -> None:
        self.venv.close()

    # ------------------------------------------------ SB3's per-env attribute API
    def _indices(self, indices: VecEnvIndices) -> Sequence[int]:
        if indices is None:
            return range(self.num_envs)
        if isinstance(indices, int):
            return [indices]
        return list(indices)

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        """The attribute of the one batched env, once per requested sub-env."""
        value = getattr(self.venv, attr_name)
        return [value for _ in self._indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        raise AttributeError(
            f"NativeVecEnv: the sub-envs share one engine; cannot set {attr_name!r} per sub-env"
        )

    def env_method(
        self, method_name: str, *method_args: Any, indices: VecEnvIndices = None, **kwargs: Any
    ) -> list[Any]:
        method = getattr(self.venv, method_name)
        return [method(*method_args, **kwargs) for _ in self._indices(indices)]

    def env_is_wrapped(
        self, wrapper_class: type[gym.Wrapper], indices: VecEnvIndices = None
    ) -> list[bool]:
        return [False for _ in self._indices(indices)]


class GroupedVecEnv(VecEnv):
    """Groups of native vector envs with different env options, stepped side by side as one.

    Each group is a :class:`NativeVecEnv` of its own options (e.g. another reference mixture
    and opening weight, ``TrainConfig.env_groups``); the grouped env's sub-envs are the first
    group's, then the second's, and so on. ``seed(s)`` seeds sub-env ``k`` (over all groups)
    with ``s + k``, as one :class:`NativeVecEnv` of all of them would, so each group steps
    exactly as a :class:`NativeVecEnv` seeded ``s + offset`` (``tests/agents/test_vec_env.py``).

    Args:
        groups: the groups; their observation and action spaces must be equal.

    Raises:
        ValueError: no group, or groups whose spaces differ (the message names the group).
    """

    def __init__(self, groups: Sequence[NativeVecEnv]) -> None:
        if not groups:
            raise ValueError("GroupedVecEnv needs at least one group")
        first = groups[0]
        for j, g in enumerate(groups[1:], start=1):
            for name in ("observation_space", "action_space"):
                if getattr(g, name) != getattr(first, name):
                    raise ValueError(
                        f"GroupedVecEnv: group {j}'s {name} {getattr(g, name)} differs from "
                        f"group 0's {getattr(first, name)}"
                    )
        self.groups = list(groups)
        sizes = [g.num_envs for g in self.groups]
        self._starts = np.concatenate([[0], np.cumsum(sizes)]).astype(int)
        self.render_mode = None
        super().__init__(int(sum(sizes)), first.observation_space, first.action_space)
        self._actions: np.ndarray | None = None

    def _slices(self):
        return [
            (g, slice(a, b))
            for g, a, b in zip(self.groups, self._starts[:-1], self._starts[1:], strict=True)
        ]

    def reset(self) -> np.ndarray:
        for g, s in self._slices():
            g._seeds = self._seeds[s]
            g._options = self._options[s]
        obs = np.concatenate([g.reset() for g in self.groups])
        self.reset_infos = [{} for _ in range(self.num_envs)]
        self._reset_seeds()
        self._reset_options()
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions).reshape((self.num_envs, *self.action_space.shape))

    def step_wait(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[dict[str, Any]]]:
        parts = [g.step(self._actions[s]) for g, s in self._slices()]
        infos: list[dict[str, Any]] = []
        for part in parts:
            infos.extend(part[3])
        return (
            np.concatenate([p[0] for p in parts]),
            np.concatenate([p[1] for p in parts]),
            np.concatenate([p[2] for p in parts]),
            infos,
        )

    def close(self) -> None:
        for g in self.groups:
            g.close()

    def _locate(self, indices: VecEnvIndices) -> list[tuple[NativeVecEnv, int]]:
        if indices is None:
            indices = range(self.num_envs)
        elif isinstance(indices, int):
            indices = [indices]
        out = []
        for k in indices:
            j = int(np.searchsorted(self._starts, k, side="right")) - 1
            out.append((self.groups[j], k - int(self._starts[j])))
        return out

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        """The attribute of each requested sub-env's group."""
        return [g.get_attr(attr_name, k)[0] for g, k in self._locate(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        raise AttributeError(
            f"GroupedVecEnv: the sub-envs of a group share one engine; cannot set {attr_name!r}"
        )

    def env_method(
        self, method_name: str, *method_args: Any, indices: VecEnvIndices = None, **kwargs: Any
    ) -> list[Any]:
        return [
            g.env_method(method_name, *method_args, indices=k, **kwargs)[0]
            for g, k in self._locate(indices)
        ]

    def env_is_wrapped(
        self, wrapper_class: type[gym.Wrapper], indices: VecEnvIndices = None
    ) -> list[bool]:
        return [False for _ in self._locate(indices)]
