"""PPO anchored to the policy it starts from: a reward penalty for leaving it.

PPO fine-tuning of a DAgger student on the family mixture moves the whole policy: on the ramp
oracle's student it cut the openings on the moving references (``sine``, ``chirp``) and, on
validation, also raised the openings on the references that hold still (``step_ladder``
69 → 94, ``end_stop_holds`` 47 → 85 per min) where the student was already good
(``docs/agents.md``). A behaviour-regularised objective keeps the start where leaving it does
not pay: every step's reward becomes

    r'_t = r_t − anchor_weight · |a_t − a⁰(o_t)|

with a_t the (clipped) signed duty the learner applied and a⁰(o_t) the deterministic action
of the ``init_from`` policy on the same observation. It is the reward-level form of a KL
penalty towards the start (for two Gaussians of equal width the KL is quadratic in the
mean difference; the L1 form matches the L1-fitted students and keeps a zero-cost region at
exact agreement). The weight may differ per sub-env (``TrainConfig.env_groups[j]
.anchor_weight``: hold the start on some reference families, free it on others). Only
training sees it: evaluation, the learning curve's returns (``VecMonitor`` sits inside this
wrapper) and the scoreboard use the env's reward. With ``TrainConfig.init_widen`` the learner
observes new trailing entries the anchor never saw (:mod:`agents.widen`); the anchor then
reads the observation's first ``inputs`` entries, its own.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper


class AnchorVecEnv(VecEnvWrapper):
    """Subtract ``weight · |a − anchor(obs)|`` from every reward of ``venv``.

    Args:
        venv: the training vector env (its observations are what ``anchor`` was trained on).
        anchor: an SB3 policy (``model.policy``) whose deterministic action is the anchor.
        weight: penalty per unit of duty deviation [reward units per duty], >= 0: one number
            for every sub-env, or one per sub-env (a sequence of ``venv.num_envs`` numbers).
        inputs: the anchor reads the first ``inputs`` entries of each observation (a widened
            learner's observation extends the anchor's with trailing entries); None: all.
    """

    def __init__(
        self,
        venv: VecEnv,
        anchor: Any,
        weight: float | Sequence[float],
        inputs: int | None = None,
    ) -> None:
        super().__init__(venv)
        size = int(venv.observation_space.shape[0])
        if inputs is not None and not 1 <= int(inputs) <= size:
            raise ValueError(f"AnchorVecEnv inputs={inputs!r} must be in [1, {size}]")
        self.inputs = size if inputs is None else int(inputs)
        if np.ndim(weight) > 1 or (np.ndim(weight) == 1 and len(weight) != venv.num_envs):
            raise ValueError(
                f"AnchorVecEnv weight={weight!r}: one number or one per sub-env ({venv.num_envs})"
            )
        weights = np.broadcast_to(np.asarray(weight, np.float64), (venv.num_envs,)).copy()
        if not (np.all(np.isfinite(weights)) and np.all(weights >= 0.0)):
            raise ValueError(f"AnchorVecEnv weight={weight!r} must be finite numbers >= 0")
        self.anchor = anchor
        self.weight = weights
        self._obs: np.ndarray | None = None
        self._actions: np.ndarray | None = None
        low, high = venv.action_space.low, venv.action_space.high
        self._low, self._high = np.asarray(low, np.float64), np.asarray(high, np.float64)

    def anchor_actions(self, obs: np.ndarray) -> np.ndarray:
        """The anchor policy's deterministic, clipped actions for a batch of observations."""
        actions, _ = self.anchor.predict(obs[:, : self.inputs], deterministic=True)
        return np.clip(np.asarray(actions, np.float64), self._low, self._high)

    def reset(self) -> np.ndarray:
        self._obs = self.venv.reset()
        return self._obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.clip(np.asarray(actions, np.float64), self._low, self._high)
        self.venv.step_async(actions)

    def step_wait(self):
        obs, rewards, dones, infos = self.venv.step_wait()
        if self._obs is None or self._actions is None:
            raise RuntimeError("AnchorVecEnv.step_wait before reset and step_async")
        deviation = np.abs(self._actions - self.anchor_actions(self._obs))
        penalty = self.weight * deviation.reshape(len(rewards), -1).sum(axis=1)  # per sub-env
        for info, p in zip(infos, penalty, strict=True):
            info["anchor_penalty"] = float(p)
        self._obs = obs  # after an episode's end: the next episode's first observation
        return obs, (rewards - penalty).astype(rewards.dtype), dones, infos
