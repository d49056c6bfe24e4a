"""Asymmetric actor-critic: the critic sees the privileged plant states, the actor does not.

The coil temperatures, the free-wheel diode and the valves' spread are hidden from an ECU (the
partial observability of this plant). In training the value function may use what the
simulator knows: with ``env_kwargs.privileged=true`` the observation ends with the 7 true
plant states (:class:`~pneumo_env.envs.observation.ObservationLayout`); :class:`AsymmetricPolicy`
(a PPO ``ActorCriticPolicy``) multiplies the actor's input by :func:`actor_mask` — 1 for what
an ECU measures, 0 for the privileged entries — so the action never depends on them, while
the critic's network reads everything. The exported actor (:mod:`agents.export`) applies the
same mask, so the deployed policy needs no privileged input (a test checks the action does not
change with it).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch
from stable_baselines3.common.policies import ActorCriticPolicy
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor


def actor_mask(env_kwargs: dict[str, Any], size: int | None = None) -> np.ndarray:
    """1.0 for each observation entry the actor may use, 0.0 for the privileged ones.

    Args:
        env_kwargs: the env's options (they fix the layout).
        size: the agent's observation size if a wrapper appends entries after the env's
            (the residual wrapper's base duty): those are ECU-side and get 1.0.
    """
    from pneumo_env.envs.observation import ObservationLayout

    layout = ObservationLayout.from_env_kwargs(env_kwargs)
    mask = np.ones(layout.size if size is None else size, np.float32)
    mask[layout.privileged_states] = 0.0
    return mask


class MaskedFlatten(BaseFeaturesExtractor):
    """Flatten, then zero the masked entries (the actor's extractor)."""

    def __init__(self, observation_space: Any, mask: list[float]) -> None:
        super().__init__(observation_space, int(np.prod(observation_space.shape)))
        self.register_buffer("mask", torch.as_tensor(mask, dtype=torch.float32))

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        return torch.flatten(observations, start_dim=1) * self.mask


class AsymmetricPolicy(ActorCriticPolicy):
    """PPO's MLP policy with separate extractors: the actor's masks the privileged entries."""

    def __init__(self, *args: Any, actor_mask: list[float], **kwargs: Any) -> None:
        kwargs["share_features_extractor"] = False
        super().__init__(*args, **kwargs)
        self.actor_mask = list(actor_mask)
        self.pi_features_extractor = MaskedFlatten(self.observation_space, self.actor_mask)
        self.features_extractor = self.pi_features_extractor

    def _get_constructor_parameters(self) -> dict[str, Any]:
        data = super()._get_constructor_parameters()
        data["actor_mask"] = self.actor_mask
        return data
