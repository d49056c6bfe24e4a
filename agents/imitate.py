"""Behaviour cloning and DAgger from the lookahead oracle. Read top to bottom.

Usage::

    python -m agents.imitate --config configs/agents/v1_dagger.yaml
    python -m agents.imitate --config configs/agents/v1_dagger.yaml --set iterations=1  # BC

The expert is :class:`baselines.oracle.OracleController`: it plans on the true plant state
and parameters (privileged), the student sees only the env's observation (what an ECU has).
DAgger (Ross, Gordon & Bagnell 2011) in its usual form:

* iteration 0 rolls out the oracle itself (``beta = 1``) and records (observation, oracle
  action) pairs: that alone, trained once, is behaviour cloning;
* iteration i > 0 rolls out a mixture: each env and step executes the oracle's action with
  probability ``beta_i = beta_decay**i`` and the student's otherwise, and *always* records
  the oracle's action at the state reached, so the data covers the states the student's own
  mistakes lead to;
* after each iteration the student is trained by regression on everything collected so far
  (the aggregate), continuing from its previous weights.

The student is the actor of an SB3 PPO ``MlpPolicy`` (its Gaussian mean regressed onto the
oracle's duty, its log-std left at ``log_std_init``), saved as an ordinary PPO ``model.zip``
with a ``config.yaml`` the loader, the exporter, the suite and ``agents.train --set
init_from=...`` (RL fine-tuning) all read like any other run's.

With ``residual`` the student is a residual agent of a base controller: it observes the
base's duty too and is labelled with the correction that turns that duty into the oracle's
(:class:`agents.residual.BatchedResidual`).

Data: the training envs are the suite's TRAIN split only (a family mixture of TRAIN member
seeds, env seeds ``seed``, ``seed+1``, ...; keep them clear of the TEST seeds 1000-1999 and of
the validation seeds); the oracle's own cost weight is ``oracle.opening_weight``.

Outputs under ``runs/<name>/``: ``model.zip``, ``config.yaml`` (resolved, with the package
versions), ``imitation.csv`` (per iteration: samples, training loss, and the student's mean
|e| and openings on its own rollout share; with the parameter head its MSE on the aggregate and
its mean R^2 on each iteration's new data) and ``dataset_stats.json`` (with the head: each
parameter's R^2 on the last iteration's new data).
"""

from __future__ import annotations

import dataclasses
import json
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from agents.train import _plant_version, apply_overrides, make_env, save_model
from pneumo_env.cliutil import ArgumentParser, cli_main, user_input
from pneumo_env.files import ensure_writable_dir, write_text
from pneumo_env.loading import from_mapping, read_mapping
from pneumo_env.provenance import git_revision, package_version
from pneumo_env.validation import (
    check_bool,
    check_choice,
    check_int,
    check_mapping,
    check_range,
    check_str,
)

LOSSES = {"mse": "mse_loss", "l1": "l1_loss"}
"""Regression losses of :attr:`ImitationConfig.loss`: name -> ``torch.nn.functional`` loss."""

PARAMETER_LABELS = (
    "supply_coil_temperature_c", "supply_freewheel_diode", "supply_discharge_coefficient",
    "supply_spring_preload_n", "exhaust_coil_temperature_c", "exhaust_freewheel_diode",
    "exhaust_discharge_coefficient", "exhaust_spring_preload_n", "supply_pressure_pa",
    "static_friction_n", "coulomb_friction_n", "viscous_friction_n_s_per_m",
)  # fmt: skip
"""The episode's randomised plant parameters (``pneumo_env.randomization.episode_summary``
names) the auxiliary head of :attr:`ImitationConfig.aux_parameter_weight` regresses."""


@dataclass
class ImitationConfig:
    """One imitation run."""

    name: str = "v1_dagger"
    """Run name: outputs go to ``<out_dir>/<name>/``."""
    env_id: str = "PneumoActuatorRandomized-v1"
    """Registered env ID the data is collected on."""
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    """Keyword arguments of the env (observation options, reference, episode length, reward)."""
    n_envs: int = 16
    """Envs stepped together (one native vector env)."""
    seed: int = 40_000
    """Seed of torch, the mixture coin and the envs (sub-env i first reset with seed + i)."""
    oracle: dict[str, Any] = field(default_factory=dict)
    """Fields of :class:`baselines.oracle.OracleConfig` (the expert)."""
    iterations: int = 5
    """DAgger iterations (1: behaviour cloning only)."""
    steps_per_iteration: int = 3000
    """Env steps per env per iteration (samples per iteration: this × n_envs)."""
    beta_decay: float = 0.5
    """beta_i = beta_decay**i: probability that a step executes the oracle's action."""
    epochs: int = 10
    """Passes over the aggregate dataset after each iteration."""
    batch_size: int = 512
    learning_rate: float = 1e-3
    """Adam step size of the regression."""
    loss: str = "mse"
    """Regression loss of the student: ``"mse"`` fits the conditional mean of the oracle's
    duty, ``"l1"`` its conditional median. Where the history cannot tell whether the oracle
    fires a pulse (its actions are mostly exact zeros and pulses of 0.2-1 duty), the mean is
    a sub-threshold duty that moves no valve; the median is the more likely of the two."""
    zero_weight: float = 1.0
    """Weight, in the student's regression loss, of the samples whose oracle action is an
    exact zero (no pulse); the others weigh 1. With ``loss: l1`` the student then fits the
    weighted median: in a state where the oracle fires a pulse with probability p and waits
    otherwise, the student fires only if p > zero_weight / (1 + zero_weight) (1: p > 1/2, the
    plain median; 2: p > 2/3), to bias the states where the history cannot tell toward no
    pulse (the fine-band students fire twice as often as their teacher). 1: unweighted (bit
    for bit the plain loss). Weights 2 and 4 moved the students along the error-openings
    front, not past it (``docs/agents.md``, "Pulses the student fires")."""
    aux_parameter_weight: float = 0.0
    """Weight of an auxiliary loss: a linear head on the actor's last hidden layer regresses
    the episode's randomised plant parameters (:data:`PARAMETER_LABELS`, standardised by the
    first iteration's data; privileged labels, used in training only), so that the actor's
    features must identify the plant from the history, which is what separates the oracle
    (planning on the true parameters) from its students (``docs/agents.md``, "What the
    oracle knows that its students do not"). The head is not part of the saved agent.
    0: off (bit for bit the plain regression). Tried at 0.1 and 0.5: the head learnt the
    ~380 training plants, not to recognise a plant (R^2 on new data below 0 for all but the
    coils), and the students scored as without it (``docs/agents.md``, "Which parameters
    matter, and which the students can identify")."""
    residual: dict[str, Any] | None = None
    """Imitate as a residual agent (:class:`agents.residual.ResidualConfig` fields, e.g.
    ``{base: resistance_feedforward, scale: 2.0}``): the student observes the env's
    observation with the base controller's duty appended and outputs the correction, its
    label is ``clip((u_oracle − u_base) / scale, −1, 1)`` and, where it drives, the applied
    duty is ``clip(u_base + scale · a, −1, 1)`` (:class:`agents.residual.BatchedResidual`).
    ``scale: 2`` lets the student represent every oracle duty. The saved run is an ordinary
    residual agent (its ``config.yaml`` carries the frozen base config), so the loader, the
    suite and ``agents.train`` (``init_from`` with the same ``residual``) read it like one
    trained by RL. None: the plain student."""
    value_warmup_steps: int = 0
    """After the last iteration: env steps per env of the student alone whose discounted
    returns (``gamma``) the PPO critic is regressed onto, so that RL fine-tuning
    (``init_from``) does not start from a random critic's advantages; 0: no warm-up."""
    gamma: float = 0.98
    """Discount of the warm-up returns (use the fine-tuning run's ``gamma``)."""
    policy_kwargs: dict[str, Any] = field(default_factory=dict)
    """``policy_kwargs`` of the SB3 PPO policy (``net_arch``, ``log_std_init``, ...)."""
    features: dict[str, Any] | None = None
    """Magnified-error inputs in front of the student's MLP (:class:`agents.features.
    FeatureConfig` fields, e.g. ``{error_gain: 100}``); they are part of the saved network,
    so PPO fine-tuning from it (``init_from``) keeps them. None: the raw observation."""
    out_dir: str = "runs"
    """Parent folder of the run folder."""
    progress: bool = True
    """Print one line per iteration."""

    def __post_init__(self) -> None:
        o = "ImitationConfig"
        for name in ("n_envs", "iterations", "steps_per_iteration", "epochs", "batch_size"):
            check_int(o, name, getattr(self, name), 1)
        check_int(o, "seed", self.seed, 0)
        check_int(o, "value_warmup_steps", self.value_warmup_steps, 0)
        check_range(o, "gamma", self.gamma, 0.0, 1.0, hi_open=True)
        check_range(o, "beta_decay", self.beta_decay, 0.0, 1.0)
        check_range(o, "zero_weight", self.zero_weight, 0.0, 1e3, lo_open=True)
        check_range(o, "aux_parameter_weight", self.aux_parameter_weight, 0.0, 1e3)
        check_range(o, "learning_rate", self.learning_rate, 0.0, 1.0, lo_open=True)
        check_bool(o, "progress", self.progress)
        check_choice(o, "loss", self.loss, LOSSES)
        if self.features is not None:
            from agents.features import FeatureConfig

            FeatureConfig.from_dict(self.features)  # validates
        if self.residual is not None:
            from agents.residual import ResidualConfig

            check_mapping(o, "residual", self.residual)
            ResidualConfig.from_dict(self.residual)  # validates
        for name in ("name", "env_id", "out_dir"):
            check_str(o, name, getattr(self, name))

    @classmethod
    def from_yaml(cls, path: str | Path, overrides: list[str] | None = None) -> ImitationConfig:
        """Load a YAML config; ``overrides`` are ``key=value`` strings (values parsed as YAML).

        Raises:
            UserError: a missing or malformed file, a bad override, an unknown or invalid field.
        """
        data = apply_overrides(read_mapping(path, "ImitationConfig"), overrides)
        return from_mapping(cls, data)


def check_env(cfg: ImitationConfig) -> None:
    """Build the env and the oracle once, so that a bad ID, option or oracle field fails
    before any data is collected.

    Raises:
        UserError: naming the config field.
    """
    import gymnasium as gym

    import pneumo_env  # noqa: F401  (registers the IDs)

    with user_input("ImitationConfig.env_id/env_kwargs", (gym.error.Error,)):
        gym.make(cfg.env_id, **cfg.env_kwargs).close()
    if cfg.residual is not None:  # the base controller must be able to read the env
        with user_input("ImitationConfig.residual"):
            make_env(cfg.env_id, cfg.env_kwargs, cfg.residual).close()
    with user_input("ImitationConfig.oracle"):
        make_oracle(cfg)


def make_oracle(cfg: ImitationConfig) -> Any:
    from baselines import make_policy

    return make_policy("oracle", dict(cfg.oracle))


def make_student(cfg: ImitationConfig) -> Any:
    """An untrained PPO model on one env of the run (its policy is the student; a residual
    student's env is the residual wrapper, whose observation has the base duty appended)."""
    from stable_baselines3 import PPO

    env = make_env(cfg.env_id, cfg.env_kwargs, cfg.residual)
    kwargs = dict(cfg.policy_kwargs)
    if cfg.features is not None:
        from agents.features import features_policy_kwargs

        kwargs.update(features_policy_kwargs(cfg.features, cfg.env_kwargs))
    return PPO("MlpPolicy", env, seed=cfg.seed, device="cpu", policy_kwargs=kwargs)


def student_actions(policy: Any, obs: np.ndarray) -> np.ndarray:
    """The deterministic action (the Gaussian mean clipped to [-1, 1]) of each row."""
    import torch

    with torch.no_grad():
        mean = policy.get_distribution(torch.as_tensor(obs, dtype=torch.float32)).distribution.mean
    return np.clip(mean.numpy().astype(np.float64), -1.0, 1.0)


def parameter_labels(venv) -> np.ndarray:
    """(num_envs, len(PARAMETER_LABELS)) array of each sub-env's current episode parameters
    (the diodes as 0/1), in the units of their names."""
    from pneumo_env.randomization import ABSOLUTE_ZERO_C

    rows = []
    for p in venv.params:
        row = []
        for v in (p.supply, p.exhaust):
            row += [v.coil_temperature_k + ABSOLUTE_ZERO_C, float(v.off_phase == "diode"),
                    v.discharge_coefficient, v.spring_preload_n]  # fmt: skip
        c = p.cylinder
        row += [p.supply_pressure_pa, c.static_friction_n, c.coulomb_friction_n,
                c.viscous_friction_n_s_per_m]  # fmt: skip
        rows.append(row)
    return np.array(rows, dtype=np.float64)


def collect(venv, expert, student, obs, info, beta, rng, steps, labels=False, residual=None):
    """``steps`` steps of the beta-mixture of ``expert`` and ``student`` on ``venv``.

    Args:
        expert: a batched policy (``predict(obs, state, episode_start, deterministic)``; its
            ``observe(env, info)`` is called after every step if it has one, as the oracle
            needs); its action is recorded at every step.
        student: ``student(obs) -> (n, 1) actions``; it drives each env at each step with
            probability ``1 - beta``.
        labels: also record each observation's episode parameters (:func:`parameter_labels`).
        residual: None, or an :class:`agents.residual.BatchedResidual` (whose base has seen
            every step of ``venv`` so far): the student then observes and outputs the
            residual form, and the recorded pairs are (augmented observation, residual label).

    Returns:
        The observations and the expert's actions (flattened over steps and envs), the new
        ``obs`` and ``info``, the student-driven steps' summed |e| [fraction of stroke],
        summed openings and count, and the parameter labels (flattened like the actions; None
        unless ``labels``).
    """
    n = venv.num_envs
    width = obs.shape[1] + (0 if residual is None else residual.extra_inputs)
    xs = np.empty((steps, n, width), dtype=np.float32)
    ys = np.empty((steps, n), dtype=np.float32)
    ps = np.empty((steps, n, len(PARAMETER_LABELS))) if labels else None
    current = parameter_labels(venv) if labels else None
    starts = np.zeros(n, dtype=np.bool_)
    observe = getattr(expert, "observe", None)
    student_err, student_open, student_steps = 0.0, 0.0, 0
    stroke = np.array([p.cylinder.stroke_m for p in venv.params])
    ref_col = venv.observation_layout.reference
    for k in range(steps):
        reference = obs[:, ref_col].astype(np.float64)  # the reference of this step
        act, _ = expert.predict(obs, None, starts, True)
        act = np.array(act, dtype=np.float64).reshape(n, 1)
        if residual is None:
            x, ys[k] = obs, act[:, 0]
        else:  # the oracle's duty as the residual that reproduces it on this step's base
            x, ys[k] = residual.observe(obs), residual.label(act)[:, 0]
        xs[k] = x
        if labels:
            ps[k] = current  # the parameters of the episode ``obs`` belongs to
        own = rng.random(n) >= beta  # the rows the student drives this step
        if own.any():
            a = student(x[own])
            act[own, 0] = (a if residual is None else residual.apply(a, own))[:, 0]
        obs, _, terminated, truncated, info = venv.step(act.astype(np.float32))
        starts = terminated | truncated
        if residual is not None:
            residual.ended(starts)
        if labels and starts.any():  # same-step autoreset: ``obs`` is the new episode's
            current = parameter_labels(venv)
        if observe is not None:
            observe(venv, info)
        if own.any():
            x = info["state"]["piston_position_m"] / stroke
            student_err += float(np.abs(reference - x)[own].sum())
            o = info["openings"]
            student_open += float((o["supply"] + o["exhaust"])[own].sum())
            student_steps += int(own.sum())
    flat = (xs.reshape(-1, width), ys.reshape(-1))
    flat_ps = None if ps is None else ps.reshape(-1, ps.shape[2])
    return (*flat, obs, info, (student_err, student_open, student_steps), flat_ps)


def regress(params, predict, x, y, cfg, rng, loss_name="mse", weight=None, extra=None) -> float:
    """``cfg.epochs`` passes of minibatch regression (``loss_name``: ``"mse"`` or ``"l1"``)
    of ``predict(x)`` onto ``y`` (both (n, 1) tensors), Adam on ``params``; returns the last
    epoch's mean loss. ``weight``: None (every sample weighs 1) or an (n, 1) tensor of sample
    weights (each minibatch's loss is then the weighted mean). ``extra``: None or
    ``extra(idx, pred) -> scalar tensor`` added to each minibatch's loss (``pred`` is that
    minibatch's ``predict`` output)."""
    import torch

    loss_fn = getattr(torch.nn.functional, LOSSES[loss_name])
    opt = torch.optim.Adam(params, lr=cfg.learning_rate)
    loss_sum = 0.0
    for _ in range(cfg.epochs):
        order = torch.as_tensor(rng.permutation(len(y)))
        loss_sum, batches = 0.0, 0
        for i in range(0, len(y), cfg.batch_size):
            idx = order[i : i + cfg.batch_size]
            pred = predict(x[idx])
            if weight is None:
                loss = loss_fn(pred, y[idx])
            else:
                w = weight[idx]
                loss = (loss_fn(pred, y[idx], reduction="none") * w).sum() / w.sum()
            if extra is not None:
                loss = loss + extra(idx, pred)
            opt.zero_grad()
            loss.backward()
            opt.step()
            loss_sum, batches = loss_sum + loss.item(), batches + 1
        loss_sum /= batches
    return loss_sum


class ParameterHead:
    """The auxiliary head of :attr:`ImitationConfig.aux_parameter_weight`: a linear map from
    the actor's last hidden layer to the standardised episode parameters.

    The standardisation (mean and standard deviation of each label) is fixed by the first
    data it sees; a label that does not vary there (a parameter the env does not randomise)
    is left out of the loss.
    """

    def __init__(self, policy: Any, n_labels: int) -> None:
        import torch

        self.policy = policy
        self.linear = torch.nn.Linear(policy.mlp_extractor.latent_dim_pi, n_labels)
        self.mean = self.std = None
        self.used: np.ndarray | None = None

    def standardise(self, labels: np.ndarray) -> np.ndarray:
        """(n, n_labels) float32 targets (a left-out label's column is 0)."""
        if self.mean is None:
            self.mean, self.std = labels.mean(axis=0), labels.std(axis=0)
            self.used = self.std > 1e-9 * np.maximum(np.abs(self.mean), 1.0)
        z = (labels - self.mean) / np.where(self.used, self.std, 1.0)
        return np.where(self.used, z, 0.0).astype(np.float32)

    def latent(self, x: Any) -> Any:
        p = self.policy
        return p.mlp_extractor.forward_actor(p.extract_features(x, p.pi_features_extractor))

    def mse(self, xs: np.ndarray, labels: np.ndarray) -> np.ndarray:
        """Mean square error of each label's standardised prediction (0 for left-out ones)."""
        import torch

        z = self.standardise(labels)
        with torch.no_grad():
            pred = self.linear(self.latent(torch.as_tensor(xs))).numpy()
        return np.where(self.used, ((pred - z) ** 2).mean(axis=0), 0.0)

    def r2(self, xs: np.ndarray, labels: np.ndarray) -> np.ndarray:
        """Coefficient of determination of each used label on (``xs``, ``labels``), NaN for
        the left-out ones."""
        res = self.mse(xs, labels)
        var = self.standardise(labels).var(axis=0)
        return np.where(self.used & (var > 0), 1.0 - res / np.where(var > 0, var, 1.0), np.nan)


def fit(policy, xs, ys, cfg, rng, head=None, labels=None) -> float:
    """Regress the actor's Gaussian mean onto the expert's actions ``ys`` (``cfg.loss``; the
    oracle's zeros weighted by ``cfg.zero_weight``); with a :class:`ParameterHead` ``head``
    and the samples' parameter ``labels``, plus ``cfg.aux_parameter_weight`` times the head's
    mean square error on the standardised labels (the actor's hidden layers and the head are
    trained together). Returns the last epoch's mean total loss."""
    import torch

    params = list(policy.mlp_extractor.policy_net.parameters()) + list(
        policy.action_net.parameters()
    )
    y = torch.as_tensor(ys)[:, None]
    weight = None
    if cfg.zero_weight != 1.0:
        weight = torch.where(y == 0.0, cfg.zero_weight, 1.0).to(y.dtype)
    x = torch.as_tensor(xs)
    if head is None:
        return regress(
            params, lambda xb: policy.get_distribution(xb).distribution.mean,
            x, y, cfg, rng, cfg.loss, weight,
        )  # fmt: skip
    z = torch.as_tensor(head.standardise(labels))
    used = torch.as_tensor(head.used)
    latents = {}

    def predict(xb):  # the Gaussian mean, as SB3's DiagGaussian computes it
        latents["pi"] = head.latent(xb)
        return policy.action_net(latents["pi"])

    def extra(idx, _pred):
        err = (head.linear(latents["pi"]) - z[idx])[:, used]
        return cfg.aux_parameter_weight * (err**2).mean()

    params += list(head.linear.parameters())
    return regress(params, predict, x, y, cfg, rng, cfg.loss, weight, extra)


def warm_up_critic(cfg, venv, policy, obs, rng, residual=None) -> float:
    """Regress the critic onto the discounted returns of the student's own rollout.

    Returns are summed backwards over ``value_warmup_steps`` steps; the last
    ``5 / (1 - gamma)`` steps (whose return is cut off by the end of the segment) and the
    episode boundaries (an episode's return stops at its end) are handled by discarding that
    tail and restarting the sum at every done. Returns the last epoch's mean loss and the
    returns' variance (the loss of the best constant critic). ``residual``: as in
    :func:`collect` (the critic then reads the augmented observation).
    """
    import torch

    steps, n = cfg.value_warmup_steps, cfg.n_envs
    width = obs.shape[1] + (0 if residual is None else residual.extra_inputs)
    xs = np.empty((steps, n, width), dtype=np.float32)
    rewards = np.empty((steps, n))
    dones = np.empty((steps, n), dtype=np.bool_)
    for k in range(steps):
        x = obs if residual is None else residual.observe(obs)
        xs[k] = x
        act = student_actions(policy, x)
        if residual is not None:
            act = residual.apply(act)
        obs, rewards[k], terminated, truncated, _ = venv.step(act.astype(np.float32))
        dones[k] = terminated | truncated
        if residual is not None:
            residual.ended(dones[k])
    returns = np.zeros((steps, n))
    running = np.zeros(n)
    for k in range(steps - 1, -1, -1):
        running = rewards[k] + cfg.gamma * running * ~dones[k]
        returns[k] = running
    keep = max(1, steps - int(5 / (1 - cfg.gamma)))
    x = torch.as_tensor(xs[:keep].reshape(-1, width))
    y = torch.as_tensor(returns[:keep].reshape(-1, 1), dtype=torch.float32)
    params = list(policy.mlp_extractor.value_net.parameters()) + list(policy.value_net.parameters())
    loss = regress(params, policy.predict_values, x, y, cfg, rng)
    return loss, float(y.var(unbiased=False))


def run_config(
    cfg: ImitationConfig, rows: list[dict[str, Any]], revision: str | None = None
) -> dict[str, Any]:
    """``config.yaml`` of the run: the fields the agent loader reads of a training config
    (``algo``, the env and its options), the imitation config and the provenance."""
    import stable_baselines3
    import torch

    return {
        "name": cfg.name,
        "algo": "ppo",
        "env_id": cfg.env_id,
        "env_kwargs": cfg.env_kwargs,
        "eval_env_id": cfg.env_id,
        "eval_env_kwargs": cfg.env_kwargs,
        "normalize_obs": False,
        "residual": cfg.residual,
        "seed": cfg.seed,
        "policy_kwargs": cfg.policy_kwargs,
        "imitation": dataclasses.asdict(cfg),
        "_provenance": {
            "plant_version": _plant_version(cfg),
            "package_version": package_version(),
            "git_revision": git_revision() if revision is None else revision,
            "train_wall_s": round(sum(r["collect_s"] + r["fit_s"] for r in rows), 1),
            "samples": rows[-1]["samples"],
            "stable_baselines3": str(stable_baselines3.__version__),
            "torch": str(torch.__version__),
            "numpy": str(np.__version__),
        },
    }


def imitate(cfg: ImitationConfig) -> Path:
    """Run DAgger (BC if ``iterations`` is 1); returns the run folder."""
    revision = git_revision()  # at the start: a long run can outlive a commit
    import gymnasium as gym
    import torch
    from gymnasium.vector import AutoresetMode

    import pneumo_env  # noqa: F401  (registers the IDs)

    residual = None
    if cfg.residual is not None:  # train on, and record, every field of the base's config
        from agents.residual import ResidualConfig

        cfg = dataclasses.replace(cfg, residual=ResidualConfig.from_dict(cfg.residual).frozen())
    run_dir = ensure_writable_dir(Path(cfg.out_dir) / cfg.name, "run folder")
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(1)
    rng = np.random.default_rng(cfg.seed)
    model = make_student(cfg)
    policy = model.policy
    oracle = make_oracle(cfg)
    venv = gym.make_vec(
        cfg.env_id, num_envs=cfg.n_envs, autoreset_mode=AutoresetMode.SAME_STEP,
        threads=1, **cfg.env_kwargs,
    ).unwrapped  # fmt: skip
    obs, info = venv.reset(seed=[cfg.seed + i for i in range(cfg.n_envs)])
    oracle.bind(venv)
    oracle.reset()
    oracle.observe(venv, info)
    if cfg.residual is not None:
        from agents.residual import BatchedResidual, ResidualConfig

        residual = BatchedResidual(ResidualConfig.from_dict(cfg.residual), venv)

    xs_all: list[np.ndarray] = []
    ys_all: list[np.ndarray] = []
    ps_all: list[np.ndarray] = []
    head = ParameterHead(policy, len(PARAMETER_LABELS)) if cfg.aux_parameter_weight else None
    r2 = None
    rows = []
    for it in range(cfg.iterations):
        start = time.perf_counter()
        beta = cfg.beta_decay**it
        xs, ys, obs, info, (err, opens, own), ps = collect(
            venv, oracle, lambda o: student_actions(policy, o), obs, info, beta, rng,
            cfg.steps_per_iteration, labels=head is not None, residual=residual,
        )  # fmt: skip
        xs_all.append(xs)
        ys_all.append(ys)
        collect_s = time.perf_counter() - start
        aux = {}
        if head is not None:
            aux["aux_r2_new_data_mean"] = float("nan")  # iteration 0: no unseen data yet
            ps_all.append(ps)
            if it > 0:  # on data the head has not been fitted to yet
                r2 = head.r2(xs, ps)
                aux["aux_r2_new_data_mean"] = float(np.nanmean(r2))
            labels = np.concatenate(ps_all)
        else:
            labels = None
        loss = fit(policy, np.concatenate(xs_all), np.concatenate(ys_all), cfg, rng, head, labels)
        if head is not None:  # the head's fit on the aggregate (the loss above includes it)
            aux["aux_mse"] = float(head.mse(np.concatenate(xs_all), labels)[head.used].mean())
        row = {
            "iteration": it,
            "beta": beta,
            "samples": int(sum(len(y) for y in ys_all)),
            "loss": loss,
            "student_steps": own,
            "student_mean_abs_error_pct": 100 * err / own if own else float("nan"),
            "student_openings_per_min": opens / own * 3000 if own else float("nan"),
            "collect_s": round(collect_s, 1),
            "fit_s": round(time.perf_counter() - start - collect_s, 1),
            **aux,
        }
        rows.append(row)
        if cfg.progress:
            print(" ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}"
                           for k, v in row.items()), flush=True)  # fmt: skip
    value_loss = return_variance = None
    if cfg.value_warmup_steps:
        value_loss, return_variance = warm_up_critic(cfg, venv, policy, obs, rng, residual)
        if cfg.progress:
            print(f"critic warm-up: loss={value_loss:.4g} (returns' variance "
                  f"{return_variance:.4g})", flush=True)  # fmt: skip
    venv.close()

    ys = np.concatenate(ys_all)
    save_model(model, run_dir / "model.zip")
    config = run_config(cfg, rows, revision)
    write_text(run_dir / "config.yaml", yaml.safe_dump(config, sort_keys=False))
    header = list(rows[0])
    write_text(
        run_dir / "imitation.csv",
        "\n".join([",".join(header)] + [",".join(str(r[h]) for h in header) for r in rows]) + "\n",
    )
    stats = {
        "samples": int(len(ys)),
        "oracle_action_zero_share": float(np.mean(ys == 0.0)),
        "oracle_action_abs_mean": float(np.mean(np.abs(ys))),
        "oracle_action_square_mean": float(np.mean(ys.astype(np.float64) ** 2)),
        "oracle_action_variance": float(np.var(ys.astype(np.float64))),
        "critic_warmup_loss": value_loss,
        "critic_warmup_return_variance": return_variance,
    }
    if r2 is not None:  # the last iteration's new data, before the last fit
        stats["aux_parameter_r2_new_data"] = {
            name: (None if np.isnan(v) else round(float(v), 4))
            for name, v in zip(PARAMETER_LABELS, r2, strict=True)
        }
    write_text(run_dir / "dataset_stats.json", json.dumps(stats, indent=2) + "\n")
    return run_dir


@cli_main("python -m agents.imitate")
def main(argv: list[str] | None = None) -> int:
    """Entry point: a user error is one stderr line and exit code 2."""
    parser = ArgumentParser(prog="python -m agents.imitate", description=__doc__.splitlines()[0])
    parser.add_argument("--config", required=True, type=Path, help="YAML file of ImitationConfig")
    parser.add_argument("--set", nargs="*", default=[], metavar="KEY=VALUE",
                        help="override top-level config fields (YAML values)")  # fmt: skip
    args = parser.parse_args(argv)
    cfg = ImitationConfig.from_yaml(args.config, args.set)
    check_env(cfg)
    ensure_writable_dir(Path(cfg.out_dir) / cfg.name, "run folder")
    print(f"run written to {imitate(cfg)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
