"""Start training from a saved agent on an observation with more entries (zero weights for them).

An agent trained on the env's observation can be continued on the same observation with new
trailing entries (``reference_history``, :mod:`pneumo_env.envs.observation`: they come after
every older entry) by widening its first layers: the weights that read the old inputs are
copied, the ones that read the new inputs (the new raw entries and, with
:class:`~agents.features.ErrorFeatures`, the new magnified features) start at zero. The
widened network computes the saved policy and value exactly, whatever the new entries hold,
so training starts where the saved agent stands and learns whether the new inputs help.
``TrainConfig.init_widen`` (:mod:`agents.train`) uses it; ``tests/agents/test_widen.py``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch

from pneumo_env.errors import UserError


def _feature_index_map(old_extractor: Any, new_extractor: Any, old_size: int, new_size: int):
    """Where each input of the old first layer sits among the new one's inputs."""
    n_old = int(old_extractor.features_dim)
    n_new = int(new_extractor.features_dim)
    old_feats = n_old - old_size
    new_feats = n_new - new_size
    if old_feats < 0 or new_feats < old_feats:
        raise UserError(
            f"init_widen: the new network has {new_feats} magnified features, fewer than the "
            f"saved one's {old_feats}"
        )
    raw = np.arange(old_size)
    feats = new_size + np.arange(old_feats)
    if old_feats:  # the old features must be the new ones' first rows, term by term
        old_d = old_extractor.differences.cpu().numpy()
        new_d = new_extractor.differences.cpu().numpy()[:old_feats, :old_size]
        if not np.array_equal(old_d, new_d) or not np.array_equal(
            old_extractor.gains.cpu().numpy(), new_extractor.gains.cpu().numpy()[:old_feats]
        ):
            raise UserError("init_widen: the new features do not extend the saved agent's")
    return np.concatenate([raw, feats]), n_new


def widened_model(
    path: str, algo_cls: Any, venv: Any, reference_history: list[int] | None = None, **kwargs: Any
) -> Any:
    """A new ``algo_cls`` model on ``venv`` computing the saved model at ``path`` exactly.

    Args:
        path: a saved SB3 model (``model.zip``) of a flat ``Box`` observation.
        algo_cls: its SB3 class (PPO).
        venv: the training env; its observation must be the saved one's followed by new
            entries, with the same bounds for the old ones.
        reference_history: the indices of the new past references in the observation: the
            features extractor (:class:`~agents.features.ErrorFeatures`, if the saved model
            has one) magnifies their differences too.
        kwargs: constructor keyword arguments of the new model (seed, device, algorithm
            hyperparameters, ...), besides the policy and ``policy_kwargs``, which are the
            saved model's.

    Raises:
        UserError: the spaces or the networks do not extend the saved ones.
    """
    from agents.features import ErrorFeatures

    old = algo_cls.load(path, device="cpu")
    old_space, new_space = old.observation_space, venv.observation_space
    old_size, new_size = int(old_space.shape[0]), int(new_space.shape[0])
    if new_size < old_size or not (
        np.array_equal(old_space.low, new_space.low[:old_size])
        and np.array_equal(old_space.high, new_space.high[:old_size])
    ):
        raise UserError(
            f"init_widen: the env's observation ({new_size} entries) does not extend the saved "
            f"model's ({old_size}) with new trailing entries"
        )
    policy_kwargs = dict(old.policy_kwargs)
    if policy_kwargs.get("features_extractor_class") is ErrorFeatures:
        fx = dict(policy_kwargs.get("features_extractor_kwargs", {}))
        if reference_history:
            fx["reference_history"] = [int(j) for j in reference_history]
        policy_kwargs["features_extractor_kwargs"] = fx
    new = algo_cls(old.policy.__class__, venv, policy_kwargs=policy_kwargs, **kwargs)
    cols, n_new = _feature_index_map(
        old.policy.features_extractor, new.policy.features_extractor, old_size, new_size
    )
    old_state = old.policy.state_dict()
    new_state = new.policy.state_dict()
    with torch.no_grad():
        for key, value in old_state.items():
            target = new_state[key]
            if key.endswith(("differences", "gains")) and "features_extractor" in key:
                continue  # the new extractor's own (checked to extend the old)
            if value.shape == target.shape:
                target.copy_(value)
            elif value.ndim == 2 and target.shape == (value.shape[0], n_new):
                target.zero_()
                target[:, torch.as_tensor(cols)] = value
            else:
                raise UserError(
                    f"init_widen: {key} has shape {tuple(value.shape)} in the saved model and "
                    f"{tuple(target.shape)} in the new one"
                )
    new.policy.load_state_dict(new_state)
    return new
