"""Magnified tracking-error features: the policy's first layer sees errors at their own scale.

The errors that matter on this plant are 0.1-1 % of stroke and the piston moves 0.01-1 % of
stroke per PWM period, while the observation's entries span the stroke (``position``,
``reference`` and the position history in [−0.25, 1.25]). An MLP fed raw entries has to
resolve differences of 1e-3 of its input range, and a regression on oracle actions (DAgger,
:mod:`agents.imitate`) has to learn them from the weights of its first layer. This extractor
appends, before the MLP,

    tanh(error_gain · (r − y_k))          k = t, t−1, …, t−h   (h + 1 entries)
    tanh(velocity_gain · (y_k − y_{k+1}))  k = t, …, t−h+1      (h entries)
    tanh(velocity_gain · (r_k − r_{k+1}))  k = t, …, t−h_r+1    (h_r entries, with the
                                                                  env's reference_history)
    tanh(error_gain · (r − x)), tanh(velocity_gain · v)          (2 entries, with the env's
                                                                  privileged states: true
                                                                  position x, velocity v)

with ``r`` the reference and ``y_k`` the measured positions of the observation (its
``position`` and ``position_history``, :class:`~pneumo_env.envs.observation.ObservationLayout`),
to the raw observation. At a gain of 100 a 1 % error reads 0.76 and a 0.1 % error 0.10.
It is part of the policy network (a :class:`BaseFeaturesExtractor`), so the saved model,
the evaluation harness and the ONNX export (:mod:`agents.export`) apply it without a wrapper,
and its gains are stored in ``model.zip``.

Same idea as the residual wrapper's ``error_gain`` (:mod:`agents.residual`), which appends
the magnified errors to the env's observation instead.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor

from pneumo_env.loading import from_mapping
from pneumo_env.validation import check_range


@dataclass(frozen=True)
class FeatureConfig:
    """Gains of the magnified-error features [1 / fraction of stroke]."""

    error_gain: float = 100.0
    """g_e in tanh(g_e · (r − y_k)); > 0."""
    velocity_gain: float = 100.0
    """g_v in tanh(g_v · (y_k − y_{k+1})); > 0 (unused without a position history)."""

    def __post_init__(self) -> None:
        check_range("FeatureConfig", "error_gain", self.error_gain, 0.0, 1e5, lo_open=True)
        check_range("FeatureConfig", "velocity_gain", self.velocity_gain, 0.0, 1e5, lo_open=True)

    @classmethod
    def from_dict(cls, data: Any) -> FeatureConfig:
        """From a config mapping; unknown keys are errors naming the field."""
        return from_mapping(cls, data)


def feature_maps(
    size: int, position: int, reference: int, history: list[int], error_gain: float,
    velocity_gain: float, reference_history: list[int] | None = None,
    privileged: list[int] | None = None,
) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """``(D, g)`` with ``features = tanh(g ⊙ (D · obs))``: D is (m, size) with entries in
    {−1, 0, 1} (each row one difference, so D · obs is the float32 difference itself, rounded
    once), g the (m,) gains. Rows 0 … h: r − y_k (gain g_e); rows h+1 … 2h: y_k − y_{k+1}
    (gain g_v); then, with ``reference_history`` (indices of r_{t−1} … r_{t−h_r}), the h_r
    reference differences r_k − r_{k+1} (gain g_v: the reference moves at the piston's
    scale); then, with ``privileged`` (indices of the true position and of the piston
    velocity [stroke/period]), r − x (gain g_e) and v (gain g_v)."""
    ys = [int(position), *(int(j) for j in history)]
    rs = [int(reference), *(int(j) for j in reference_history or ())]
    n = len(ys)
    m = 2 * n - 1 + len(rs) - 1 + (2 if privileged else 0)
    d = np.zeros((m, size), np.float32)
    gains = np.empty(m, np.float32)
    for k, j in enumerate(ys):
        d[k, int(reference)], d[k, j], gains[k] = 1.0, -1.0, error_gain
    for k in range(n - 1):
        d[n + k, ys[k]], d[n + k, ys[k + 1]], gains[n + k] = 1.0, -1.0, velocity_gain
    for k in range(len(rs) - 1):
        row = 2 * n - 1 + k
        d[row, rs[k]], d[row, rs[k + 1]], gains[row] = 1.0, -1.0, velocity_gain
    if privileged:
        x, v = (int(j) for j in privileged)
        d[m - 2, int(reference)], d[m - 2, x], gains[m - 2] = 1.0, -1.0, error_gain
        d[m - 1, v], gains[m - 1] = 1.0, velocity_gain
    return d, gains


class ErrorFeatures(BaseFeaturesExtractor):
    """The raw observation followed by the magnified errors and position differences.

    Args:
        observation_space: the env's (flat Box) observation space.
        position: index of the measured position ``y_t``.
        reference: index of the reference ``r``.
        history: indices of the position history ``y_{t−1} … y_{t−h}`` (may be empty).
        error_gain, velocity_gain: see :class:`FeatureConfig`.
        reference_history: indices of the past references ``r_{t−1} … r_{t−h_r}`` (None:
            no reference features; the models saved before the option load with it).
        privileged: indices of the true position and the piston velocity (None: none).
    """

    def __init__(
        self,
        observation_space: Any,
        position: int,
        reference: int,
        history: list[int],
        error_gain: float,
        velocity_gain: float,
        reference_history: list[int] | None = None,
        privileged: list[int] | None = None,
    ) -> None:
        size = int(np.prod(observation_space.shape))
        d, g = feature_maps(
            size, position, reference, history, error_gain, velocity_gain, reference_history,
            privileged,
        )  # fmt: skip
        super().__init__(observation_space, size + g.size)
        self.register_buffer("differences", torch.as_tensor(d))
        self.register_buffer("gains", torch.as_tensor(g))

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        x = torch.flatten(observations, start_dim=1)
        return torch.cat([x, torch.tanh(self.gains * (x @ self.differences.T))], dim=1)


def features_policy_kwargs(features: Any, env_kwargs: dict[str, Any]) -> dict[str, Any]:
    """The SB3 ``policy_kwargs`` entries that put :class:`ErrorFeatures` in front of the MLP.

    Args:
        features: a :class:`FeatureConfig` mapping (``error_gain``, ``velocity_gain``).
        env_kwargs: the env's options (they fix the observation layout).
    """
    from pneumo_env.envs.observation import PRIVILEGED_NAMES, ObservationLayout

    cfg = FeatureConfig.from_dict(features)
    layout = ObservationLayout.from_env_kwargs(env_kwargs)
    hist = layout.position_history
    kwargs: dict[str, Any] = {
        "position": layout.position,
        "reference": layout.reference,
        "history": list(range(hist.start, hist.stop)),
        "error_gain": cfg.error_gain,
        "velocity_gain": cfg.velocity_gain,
    }
    if layout.reference_history:
        refs = layout.reference_history_slice
        kwargs["reference_history"] = list(range(refs.start, refs.stop))
    if layout.privileged:
        start = layout.privileged_states.start
        kwargs["privileged"] = [
            start + PRIVILEGED_NAMES.index(name) for name in ("true_position", "piston_velocity")
        ]
    return {"features_extractor_class": ErrorFeatures, "features_extractor_kwargs": kwargs}
