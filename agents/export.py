"""A trained SB3 MLP policy as plain arrays: a batch-size-independent, torch-free forward pass.

:func:`actor_from_sb3` copies the deterministic actor of a PPO or SAC ``MlpPolicy`` (and the
observation normalisation of a ``VecNormalize``, if given) into an :class:`MLPActor`: float32
weight matrices and one small numba kernel. Its ``predict`` has SB3's signature and returns
SB3's deterministic action to float32 rounding (``tests/agents/test_export.py`` checks 1e-5
on thousands of observations), with two properties the torch path lacks:

* every row is computed alone, in a fixed order, so the action of an observation does not
  depend on the batch it is in — batched evaluation equals sequential evaluation bit for bit;
* one call costs microseconds per row instead of SB3's ~180 µs per ``predict``.

Deterministic actions, as SB3 computes them:

* PPO (``DiagGaussianDistribution``): the mean, ``action_net(policy_net(obs))``, clipped to
  the action space;
* SAC (``SquashedDiagGaussianDistribution``): ``tanh(mu(latent_pi(obs)))`` rescaled from
  [−1, 1] to the action space.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numba import njit

ACTIVATIONS = {"Tanh": 0, "ReLU": 1}


@njit(cache=True, error_model="numpy")
def mlp_forward(x, flat, shapes, activation, out):
    """Dense layers ``h ← act(W·h + b)`` (no activation after the last) for each row of ``x``.

    Args:
        x: (n, d) float32 inputs.
        flat: float32, each layer's weights (row-major, out × in) then its biases.
        shapes: (L, 2) int64, (out, in) of each layer.
        activation: 0 tanh, 1 ReLU (hidden layers).
        out: (n, out_L) float32 result.
    """
    n_layers = shapes.shape[0]
    width = 0
    for k in range(n_layers):
        width = max(width, shapes[k, 0], shapes[k, 1])
    a = np.empty(width, np.float32)
    b = np.empty(width, np.float32)
    for r in range(x.shape[0]):
        for j in range(x.shape[1]):
            a[j] = x[r, j]
        offset = 0
        for k in range(n_layers):
            n_out, n_in = shapes[k, 0], shapes[k, 1]
            bias = offset + n_out * n_in
            for j in range(n_out):
                acc = np.float32(0.0)
                row = offset + j * n_in
                for m in range(n_in):
                    acc += flat[row + m] * a[m]
                v = acc + flat[bias + j]
                if k < n_layers - 1:
                    v = np.float32(np.tanh(v)) if activation == 0 else max(v, np.float32(0.0))
                b[j] = v
            for j in range(n_out):
                a[j] = b[j]
            offset = bias + n_out
        for j in range(out.shape[1]):
            out[r, j] = a[j]


@dataclass(frozen=True)
class MLPActor:
    """A deterministic MLP actor as arrays (see the module docstring)."""

    flat: np.ndarray
    """float32: every layer's weights (out × in, row-major), then its biases."""
    shapes: np.ndarray
    """(L, 2) int64: (out, in) per layer."""
    activation: int
    """Hidden activation: 0 tanh (PPO's default), 1 ReLU (SAC's default)."""
    squash: bool
    """SAC: tanh of the output, rescaled to the action bounds; PPO: the output clipped."""
    action_low: np.ndarray
    action_high: np.ndarray
    input_mask: np.ndarray | None = None
    """Asymmetric actor-critic: 1 for the entries the actor reads, 0 for the privileged ones
    (applied after the normalisation, as inside the policy). None: every entry."""
    feature_differences: np.ndarray | None = None
    """Magnified-error features (:class:`agents.features.ErrorFeatures`): (m, d) float32 D
    with entries in {−1, 0, 1}; the MLP reads ``[z, tanh(g ⊙ (D·z))]``. None: ``z`` alone."""
    feature_gains: np.ndarray | None = None
    """(m,) float32 gains g of the features."""
    obs_mean: np.ndarray | None = None
    """VecNormalize running mean (None: no normalisation)."""
    obs_var: np.ndarray | None = None
    clip_obs: float = 10.0
    epsilon: float = 1e-8

    def normalize(self, obs: np.ndarray) -> np.ndarray:
        """VecNormalize's observation transform (identity without statistics), then the
        actor's input mask."""
        z = obs
        if self.obs_mean is not None:
            z = (obs - self.obs_mean) / np.sqrt(self.obs_var + self.epsilon)
            z = np.clip(z, -self.clip_obs, self.clip_obs)
        if self.input_mask is not None:
            z = z * self.input_mask
        return z

    def forward(self, obs: np.ndarray) -> np.ndarray:
        """(n, action_dim) float32 deterministic actions of (n, obs_dim) observations."""
        x = np.ascontiguousarray(self.normalize(np.asarray(obs, dtype=np.float64)), np.float32)
        if self.feature_differences is not None:
            f = np.tanh(self.feature_gains * (x @ self.feature_differences.T))
            x = np.ascontiguousarray(np.concatenate([x, f], axis=1), np.float32)
        out = np.empty((x.shape[0], int(self.shapes[-1, 0])), np.float32)
        mlp_forward(x, self.flat, self.shapes, self.activation, out)
        if self.squash:
            t = np.tanh(out)
            return (
                self.action_low + 0.5 * (t + 1.0) * (self.action_high - self.action_low)
            ).astype(np.float32)
        return np.clip(out, self.action_low, self.action_high)

    def predict(
        self, observation: Any, state: Any = None, episode_start: Any = None, deterministic=True
    ) -> tuple[np.ndarray, Any]:
        """SB3's ``predict`` (always deterministic) for one observation or a batch."""
        obs = np.asarray(observation)
        if obs.ndim == 1:
            return self.forward(obs[None])[0], state
        return self.forward(obs), state


def _dense_layers(modules: list[Any]) -> tuple[list[Any], str]:
    import torch.nn as nn

    linears = [m for m in modules if isinstance(m, nn.Linear)]
    acts = {type(m).__name__ for m in modules if not isinstance(m, nn.Linear)}
    if len(acts) > 1 or (acts and next(iter(acts)) not in ACTIVATIONS):
        raise ValueError(f"unsupported hidden activations {sorted(acts)}; supported: Tanh, ReLU")
    return linears, next(iter(acts)) if acts else "Tanh"


def actor_from_sb3(model: Any, vecnormalize: Any = None) -> MLPActor:
    """Copy the deterministic actor of a PPO or SAC ``MlpPolicy`` into an :class:`MLPActor`.

    Args:
        model: a loaded ``stable_baselines3`` PPO or SAC model with a Box action space.
        vecnormalize: its ``VecNormalize`` (observation normalisation), or None.

    Raises:
        ValueError: another algorithm, policy or activation.
    """
    policy = model.policy
    name = type(model).__name__
    if name == "PPO":
        kind = type(policy).__name__
        if getattr(policy, "squash_output", False) or kind not in (
            "ActorCriticPolicy",
            "AsymmetricPolicy",
        ):
            raise ValueError(f"{name} with {kind}: only MlpPolicy/AsymmetricPolicy are supported")
        hidden, act = _dense_layers(list(policy.mlp_extractor.policy_net))
        layers, squash = [*hidden, policy.action_net], False
    elif name == "SAC":
        hidden, act = _dense_layers(list(policy.actor.latent_pi))
        layers, squash = [*hidden, policy.actor.mu], True
    else:
        raise ValueError(f"cannot export a {name} model; supported: PPO, SAC (MlpPolicy)")
    parts, shapes = [], []
    for layer in layers:
        w = layer.weight.detach().cpu().numpy().astype(np.float32)
        parts += [w.ravel(), layer.bias.detach().cpu().numpy().astype(np.float32)]
        shapes.append(w.shape)
    space = model.action_space
    mean = var = None
    clip, eps = 10.0, 1e-8
    if vecnormalize is not None and vecnormalize.norm_obs:
        mean = np.asarray(vecnormalize.obs_rms.mean, np.float64)
        var = np.asarray(vecnormalize.obs_rms.var, np.float64)
        clip, eps = float(vecnormalize.clip_obs), float(vecnormalize.epsilon)
    mask = getattr(policy, "actor_mask", None)
    from agents.features import ErrorFeatures

    extractor = getattr(policy, "pi_features_extractor", None) or getattr(
        policy, "features_extractor", None
    )
    diffs = gains = None
    if isinstance(extractor, ErrorFeatures):
        diffs = extractor.differences.detach().cpu().numpy().astype(np.float32)
        gains = extractor.gains.detach().cpu().numpy().astype(np.float32)
    elif extractor is not None and type(extractor).__name__ not in (
        "FlattenExtractor",
        "MaskedFlatten",
    ):
        raise ValueError(f"cannot export the features extractor {type(extractor).__name__}")
    return MLPActor(
        feature_differences=diffs,
        feature_gains=gains,
        input_mask=None if mask is None else np.asarray(mask, np.float64),
        flat=np.concatenate(parts).astype(np.float32),
        shapes=np.array(shapes, dtype=np.int64),
        activation=ACTIVATIONS[act],
        squash=squash,
        action_low=space.low.astype(np.float32),
        action_high=space.high.astype(np.float32),
        obs_mean=mean,
        obs_var=var,
        clip_obs=clip,
        epsilon=eps,
    )


def with_exported_actor(policy: Any) -> Any:
    """An agent policy of the evaluation harness (``agents.policy``/``SB3Policy``) whose SB3
    model is replaced by its exported :class:`MLPActor` (residual agents keep their base
    controller). Returns the same object, changed; its ``name`` is unchanged."""
    model = policy.model
    vecnorm = getattr(model, "vecnormalize", None)  # agents.policy.NormalizedModel
    actor = actor_from_sb3(
        getattr(model, "model", model) if vecnorm is not None else model, vecnorm
    )
    policy.model = actor
    residual = getattr(policy, "_residual", None)
    if residual is not None:
        residual.model = actor
    policy.exported = True
    return policy


def to_onnx(actor: MLPActor, path: Any, opset: int = 17) -> Any:
    """Write ``actor`` as an ONNX graph: observation (n, d) float32 -> action (n, a) float32.

    The graph is the actor exactly: the VecNormalize transform (if any), the input mask and the
    magnified-error features (if any: ``MatMul``, ``Mul``, ``Tanh``, ``Concat``), ``Gemm``
    layers with ``Tanh``/``Relu`` between them, and the output ``Clip`` (PPO) or ``Tanh``
    rescaled to the action bounds (SAC). Built from the arrays with ``onnx.helper`` (no torch
    export).

    Returns:
        The path written.
    """
    import onnx
    from onnx import TensorProto, helper, numpy_helper

    nodes, inits = [], []
    m = 0 if actor.feature_gains is None else int(actor.feature_gains.size)
    d_in = int(actor.shapes[0, 1]) - m
    d_out = int(actor.shapes[-1, 0])
    x = "observation"
    if actor.obs_mean is not None:
        scale = (1.0 / np.sqrt(actor.obs_var + actor.epsilon)).astype(np.float32)
        inits += [
            numpy_helper.from_array(actor.obs_mean.astype(np.float32), "obs_mean"),
            numpy_helper.from_array(scale, "obs_scale"),
            numpy_helper.from_array(np.float32(-actor.clip_obs), "obs_lo"),
            numpy_helper.from_array(np.float32(actor.clip_obs), "obs_hi"),
        ]
        nodes += [
            helper.make_node("Sub", [x, "obs_mean"], ["obs_centred"]),
            helper.make_node("Mul", ["obs_centred", "obs_scale"], ["obs_scaled"]),
            helper.make_node("Clip", ["obs_scaled", "obs_lo", "obs_hi"], ["obs_norm"]),
        ]
        x = "obs_norm"
    if actor.input_mask is not None:
        inits.append(numpy_helper.from_array(actor.input_mask.astype(np.float32), "input_mask"))
        nodes.append(helper.make_node("Mul", [x, "input_mask"], ["obs_masked"]))
        x = "obs_masked"
    if actor.feature_differences is not None:  # [z, tanh(g * (z @ D^T))]
        inits += [
            numpy_helper.from_array(actor.feature_differences.T.copy(), "feature_dt"),
            numpy_helper.from_array(actor.feature_gains, "feature_gains"),
        ]
        nodes += [
            helper.make_node("MatMul", [x, "feature_dt"], ["feature_diff"]),
            helper.make_node("Mul", ["feature_diff", "feature_gains"], ["feature_scaled"]),
            helper.make_node("Tanh", ["feature_scaled"], ["features"]),
            helper.make_node("Concat", [x, "features"], ["obs_features"], axis=1),
        ]
        x = "obs_features"
    offset = 0
    n_layers = actor.shapes.shape[0]
    for k in range(n_layers):
        n_out, n_in = (int(v) for v in actor.shapes[k])
        w = actor.flat[offset : offset + n_out * n_in].reshape(n_out, n_in)
        b = actor.flat[offset + n_out * n_in : offset + n_out * n_in + n_out]
        offset += n_out * n_in + n_out
        inits += [numpy_helper.from_array(w, f"w{k}"), numpy_helper.from_array(b, f"b{k}")]
        nodes.append(helper.make_node("Gemm", [x, f"w{k}", f"b{k}"], [f"h{k}"], transB=1))
        x = f"h{k}"
        if k < n_layers - 1:
            op = "Tanh" if actor.activation == 0 else "Relu"
            nodes.append(helper.make_node(op, [x], [f"a{k}"]))
            x = f"a{k}"
    low, high = actor.action_low.astype(np.float32), actor.action_high.astype(np.float32)
    inits += [numpy_helper.from_array(low, "act_low"), numpy_helper.from_array(high, "act_high")]
    if actor.squash:
        inits += [
            numpy_helper.from_array(np.float32(1.0), "one"),
            numpy_helper.from_array(((high - low) * 0.5).astype(np.float32), "half_span"),
        ]
        nodes += [
            helper.make_node("Tanh", [x], ["t"]),
            helper.make_node("Add", ["t", "one"], ["t1"]),
            helper.make_node("Mul", ["t1", "half_span"], ["t2"]),
            helper.make_node("Add", ["t2", "act_low"], ["action"]),
        ]
    else:
        nodes += [
            helper.make_node("Max", [x, "act_low"], ["lo_clipped"]),
            helper.make_node("Min", ["lo_clipped", "act_high"], ["action"]),
        ]
    graph = helper.make_graph(
        nodes,
        "pneumo_env_actor",
        [helper.make_tensor_value_info("observation", TensorProto.FLOAT, ["n", d_in])],
        [helper.make_tensor_value_info("action", TensorProto.FLOAT, ["n", d_out])],
        inits,
    )
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", opset)])
    model.doc_string = "Deterministic actor exported by pneumo-env (agents/export.py)"
    onnx.checker.check_model(model)
    onnx.save(model, str(path))
    return path
