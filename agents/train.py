"""Train a PPO or SAC agent on a pneumo-env ID from a YAML config. Read top to bottom.

Usage::

    python -m agents.train --config configs/agents/ppo_randomized.yaml
    python -m agents.train --config configs/agents/sac_randomized.yaml --set seed=3

Everything a run needs is in its config (``TrainConfig`` below, one docstring per field);
``--set key=value`` overrides any top-level field (values parsed as YAML). Outputs go under
``runs/<name>/``: ``model.zip`` (final), ``best_model.zip`` (best held-out evaluation),
``vecnormalize.pkl`` (if observations are normalised), ``config.yaml`` (the resolved config,
with a residual agent's full base-controller config and the package versions),
``learning_curve.csv`` and ``.png`` (held-out evaluations),
``checkpoints/`` and ``tb/`` (TensorBoard).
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

from pneumo_env.cliutil import ArgumentParser, cli_main, user_input
from pneumo_env.errors import UserError
from pneumo_env.files import atomic_path, ensure_writable_dir, savefig, write_text
from pneumo_env.loading import from_mapping, read_mapping
from pneumo_env.provenance import git_revision, package_version
from pneumo_env.validation import (
    check_bool,
    check_choice,
    check_int,
    check_range,
    check_str,
    is_real,
)

ALGOS = ("ppo", "sac", "recurrent_ppo")
VEC_ENVS = ("dummy", "subproc", "native")


def apply_overrides(data: dict[str, Any], overrides: list[str] | None) -> dict[str, Any]:
    """``data`` with each ``key=value`` of ``overrides`` set (values parsed as YAML).

    Raises:
        UserError: an override is not ``key=value`` or its value is not valid YAML.
    """
    for item in overrides or []:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise UserError(f"--set expects key=value, got {item!r}")
        try:
            data[key.strip()] = yaml.safe_load(value)
        except yaml.YAMLError:
            raise UserError(f"--set {item!r}: the value is not valid YAML") from None
    return data


@dataclass
class TrainConfig:
    """One training run."""

    name: str = "ppo_randomized"
    """Run name: outputs go to ``<out_dir>/<name>/``."""
    algo: str = "ppo"
    """``"ppo"`` or ``"sac"`` (stable-baselines3), ``"recurrent_ppo"`` (sb3-contrib's
    ``RecurrentPPO`` with an LSTM policy: the hidden coil temperatures, diode and spread are
    partially observable)."""
    env_id: str = "PneumoActuatorRandomized-v1"
    """Registered env ID to train on."""
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    """Keyword arguments forwarded to ``gymnasium.make``."""
    n_envs: int = 4
    """Parallel training envs."""
    vec_env: str = "dummy"
    """How the training envs are stepped: ``"dummy"`` (SB3's DummyVecEnv of ``n_envs``
    ``gymnasium.make`` envs), ``"subproc"`` (SubprocVecEnv, one process each) or ``"native"``
    (:class:`agents.vec_env.NativeVecEnv`: one batched vector env, same numbers as dummy;
    not with ``residual``)."""
    asymmetric_critic: bool = False
    """Asymmetric actor-critic (PPO): the env observes the privileged plant states
    (``env_kwargs.privileged`` must be true) and only the critic sees them; the actor's
    inputs for them are masked to zero (:class:`agents.asymmetric.AsymmetricPolicy`), so the
    deployed policy needs nothing an ECU does not have."""
    total_timesteps: int = 200_000
    """Environment steps to train for (all envs together)."""
    seed: int = 0
    """Seed of the agent, the training envs (seed, seed+1, ...) and torch. Training env k's
    first episode has the plant that ``reset(seed=seed+k)`` draws in any ID, so keep
    seed … seed+n_envs−1 clear of the seeds you evaluate on (the driving-case tables use 0–4)."""
    normalize_obs: bool = False
    """Wrap the training envs in VecNormalize (observations only)."""
    eval_env_id: str = "PneumoActuatorRandomized-v1"
    """Env ID of the periodic held-out evaluation."""
    eval_env_kwargs: dict[str, Any] = field(default_factory=dict)
    """Keyword arguments of the evaluation env."""
    eval_seeds: list[int] = field(default_factory=lambda: [10_000, 10_001, 10_002, 10_003, 10_004])
    """Held-out seeds: one deterministic evaluation episode each (never used in training)."""
    eval_every: int = 20_000
    """Evaluate every this many environment steps."""
    checkpoint_every: int = 50_000
    """Save a checkpoint every this many environment steps (0: never)."""
    algo_kwargs: dict[str, Any] = field(default_factory=dict)
    """Hyperparameters passed to the SB3 algorithm (learning_rate, n_steps, gamma, ...).
    ``learning_rate`` may be a number or ``{linear: [start, end]}``: SB3's step size moved
    linearly from ``start`` at the first update to ``end`` at ``total_timesteps``
    (:class:`LinearSchedule`)."""
    policy_kwargs: dict[str, Any] = field(default_factory=dict)
    """``policy_kwargs`` of the SB3 policy (e.g. ``net_arch``)."""
    out_dir: str = "runs"
    """Parent folder of the run folder."""
    progress_bar: bool = True
    """Show SB3's progress bar."""
    init_from: str | None = None
    """Continue training this saved model (a ``model.zip`` of an earlier run with the same
    algorithm, observation and action spaces) instead of a fresh network; its
    ``total_timesteps`` more steps are counted from 0 in this run's learning curve."""
    init_log_std: float | None = None
    """With ``init_from`` (PPO): reset the loaded policy's state-independent log-std to this
    value [log of duty] before training (None: keep the saved one). The noise PPO explores
    with is the noise its objective averages over: near the valves' opening duties a wide
    Gaussian makes the mean hedge away from them."""
    env_groups: list[dict[str, Any]] | None = None
    """Sub-env groups with their own env options: a list of ``{n_envs: k, env_kwargs: {...}}``
    whose ``n_envs`` sum to ``n_envs``; a group's ``env_kwargs`` replace those top-level keys
    of ``env_kwargs`` (e.g. another reference mixture and opening weight for some of the
    envs, so the reward can price openings per reference family); a group's optional
    ``anchor_weight`` replaces the top-level ``anchor_weight`` for its sub-envs. Sub-envs are
    numbered group after group and seeded ``seed``, ``seed + 1``, ... across them. None: every
    sub-env has ``env_kwargs``."""
    init_widen: bool = False
    """With ``init_from`` (PPO): the env observes entries the saved model did not (new trailing
    ones, e.g. ``env_kwargs.reference_history``); the saved network is widened with zero
    weights for them (:mod:`agents.widen`), so training starts from the same policy and value.
    The optimiser starts afresh."""
    anchor_weight: float = 0.0
    """With ``init_from`` (PPO): train on the reward minus ``anchor_weight · |a − a⁰(obs)|``,
    a⁰ the ``init_from`` policy's deterministic action (:mod:`agents.anchor`): leaving the
    start costs where it does not pay [reward per unit duty]. 0: no anchor."""
    residual: dict[str, Any] | None = None
    """Residual RL (:mod:`agents.residual`): ``{"base": name, "scale": s}`` trains a correction
    on top of that controller, in training and in evaluation; None: the agent acts alone."""

    def __post_init__(self) -> None:
        o = "TrainConfig"
        check_choice(o, "algo", self.algo, ALGOS)
        check_choice(o, "vec_env", self.vec_env, VEC_ENVS)
        check_bool(o, "asymmetric_critic", self.asymmetric_critic)
        if self.vec_env == "native" and self.residual is not None:
            raise UserError("TrainConfig.vec_env='native' cannot run a residual agent; use dummy")
        if self.asymmetric_critic and (
            self.algo != "ppo" or not self.env_kwargs.get("privileged", False)
        ):
            raise UserError(
                "TrainConfig.asymmetric_critic needs algo='ppo' and env_kwargs.privileged=true"
            )
        for name in ("n_envs", "total_timesteps", "eval_every"):
            check_int(o, name, getattr(self, name), 1)
        check_int(o, "checkpoint_every", self.checkpoint_every, 0)
        check_int(o, "seed", self.seed, 0)
        for name in ("normalize_obs", "progress_bar"):
            check_bool(o, name, getattr(self, name))
        for name in ("name", "env_id", "eval_env_id", "out_dir"):
            check_str(o, name, getattr(self, name))
        if self.init_from is not None:
            check_str(o, "init_from", self.init_from)
            if not Path(self.init_from).is_file():
                raise UserError(f"TrainConfig.init_from={self.init_from!r}: no such model file")
        check_bool(o, "init_widen", self.init_widen)
        if self.init_widen and (self.init_from is None or self.algo != "ppo"):
            raise UserError("TrainConfig.init_widen needs init_from and algo='ppo'")
        if self.init_log_std is not None:
            if self.init_from is None or self.algo != "ppo":
                raise UserError("TrainConfig.init_log_std needs init_from and algo='ppo'")
            check_range(o, "init_log_std", self.init_log_std, -10.0, 2.0)
        check_range(o, "anchor_weight", self.anchor_weight, 0.0, 1e6)
        if self.env_groups is not None:
            self._check_env_groups()
        if max(self.anchor_weights()) > 0.0 and (
            self.init_from is None or self.algo != "ppo" or self.normalize_obs
        ):
            raise UserError(
                f"TrainConfig.anchor_weight={self.anchor_weights()!r} (per sub-env) needs "
                "init_from and algo='ppo', "
                "without normalize_obs (the anchor acts on the saved model's raw inputs)"
            )
        if not self.name or "/" in self.name or self.name in (".", ".."):
            raise UserError(f"TrainConfig.name={self.name!r} must be a folder name (no '/')")
        if not self.eval_seeds:
            raise UserError("TrainConfig.eval_seeds must not be empty")
        for i, seed in enumerate(self.eval_seeds):
            check_int(o, f"eval_seeds[{i}]", seed, 0)
        lr = self.algo_kwargs.get("learning_rate") if isinstance(self.algo_kwargs, dict) else None
        if isinstance(lr, dict):
            LinearSchedule.from_config(lr)  # validates
        if self.residual is not None:
            from agents.residual import ResidualConfig

            if not isinstance(self.residual, dict):
                raise UserError(f"TrainConfig.residual={self.residual!r} must be a mapping")
            ResidualConfig.from_dict(self.residual)  # validates

    def _check_env_groups(self) -> None:
        groups = self.env_groups
        if not isinstance(groups, list) or not groups:
            raise UserError(f"TrainConfig.env_groups={groups!r} must be a non-empty list")
        total = 0
        for j, group in enumerate(groups):
            where = f"TrainConfig.env_groups[{j}]"
            if not isinstance(group, dict):
                raise UserError(f"{where}={group!r} must be a mapping")
            fields = ["anchor_weight", "env_kwargs", "n_envs"]
            unknown = sorted(set(group) - set(fields))
            if unknown:
                raise UserError(f"{where} has no field(s) {unknown}; fields: {fields}")
            check_int(where, "n_envs", group.get("n_envs"), 1)
            if "anchor_weight" in group:
                check_range(where, "anchor_weight", group["anchor_weight"], 0.0, 1e6)
            if not isinstance(group.get("env_kwargs", {}), dict):
                raise UserError(f"{where}.env_kwargs={group['env_kwargs']!r} must be a mapping")
            total += group["n_envs"]
        if total != self.n_envs:
            raise UserError(
                f"TrainConfig.env_groups: the groups' n_envs sum to {total}, "
                f"not n_envs={self.n_envs}"
            )

    def sub_env_kwargs(self) -> list[dict[str, Any]]:
        """The env options of each group (one mapping for all envs without ``env_groups``)."""
        if self.env_groups is None:
            return [dict(self.env_kwargs)]
        return [{**self.env_kwargs, **g.get("env_kwargs", {})} for g in self.env_groups]

    def anchor_weights(self) -> list[float]:
        """The anchor weight of each sub-env, group after group (:mod:`agents.anchor`)."""
        if self.env_groups is None:
            return [float(self.anchor_weight)] * self.n_envs
        return [
            float(g.get("anchor_weight", self.anchor_weight))
            for g in self.env_groups
            for _ in range(int(g["n_envs"]))
        ]

    def group_sizes(self) -> list[int]:
        """The number of sub-envs of each entry of :meth:`sub_env_kwargs`."""
        if self.env_groups is None:
            return [self.n_envs]
        return [int(g["n_envs"]) for g in self.env_groups]

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> TrainConfig:
        """Build from a mapping (:func:`pneumo_env.loading.from_mapping`).

        Raises:
            UserError: (a ``ValueError``) an unknown key (the message lists the valid ones),
                a value of the wrong type or out of range.
        """
        return from_mapping(cls, data)

    @classmethod
    def from_yaml(cls, path: str | Path, overrides: list[str] | None = None) -> TrainConfig:
        """Load a YAML config; ``overrides`` are ``key=value`` strings (values parsed as YAML).

        Raises:
            UserError: the file is missing, binary, invalid YAML, empty or not a mapping; an
                override is not ``key=value``; a field is unknown or invalid.
        """
        data = apply_overrides(read_mapping(path, "TrainConfig"), overrides)
        return cls.from_dict(data)


@dataclass(frozen=True)
class LinearSchedule:
    """SB3 schedule: ``start`` at progress_remaining 1 (the first update), ``end`` at 0."""

    start: float
    end: float

    def __call__(self, progress_remaining: float) -> float:
        return self.end + (self.start - self.end) * float(progress_remaining)

    @classmethod
    def from_config(cls, spec: Any) -> LinearSchedule:
        """From ``{linear: [start, end]}``; 0 <= end <= start <= 1, start > 0.

        Raises:
            UserError: another form or a value out of range, naming the field.
        """
        field_name = "TrainConfig.algo_kwargs.learning_rate"
        pair = spec.get("linear") if isinstance(spec, dict) and set(spec) == {"linear"} else None
        if not (isinstance(pair, (list, tuple)) and len(pair) == 2):
            raise UserError(f"{field_name}={spec!r} must be a number or {{linear: [start, end]}}")
        start, end = pair
        for name, v in (("start", start), ("end", end)):
            if not is_real(v) or not np.isfinite(float(v)):
                raise UserError(f"{field_name}.linear {name}={v!r} must be a finite number")
        if not (0.0 < start <= 1.0 and 0.0 <= end <= start):
            raise UserError(
                f"{field_name}.linear=[{start!r}, {end!r}] must have 0 < start <= 1 and "
                "0 <= end <= start"
            )
        return cls(float(start), float(end))


def sb3_algo_kwargs(cfg: TrainConfig) -> dict[str, Any]:
    """``cfg.algo_kwargs`` as SB3 takes them (a ``learning_rate`` mapping as a schedule)."""
    out = dict(cfg.algo_kwargs)
    if isinstance(out.get("learning_rate"), dict):
        out["learning_rate"] = LinearSchedule.from_config(out["learning_rate"])
    return out


def make_env(env_id: str, env_kwargs: dict[str, Any], residual: dict[str, Any] | None = None):
    """``gymnasium.make(env_id, **env_kwargs)``, wrapped for residual RL if ``residual``."""
    import gymnasium as gym

    import pneumo_env  # noqa: F401  (registers the IDs)

    env = gym.make(env_id, **env_kwargs)
    if residual is not None:
        from agents.residual import ResidualWrapper

        env = ResidualWrapper(env, residual)
    return env


def evaluate(model, cfg: TrainConfig, vecnorm=None) -> dict[str, float]:
    """One deterministic episode per held-out seed: return, mean |error|, openings."""
    returns, errors, openings = [], [], []
    for seed in cfg.eval_seeds:
        env = make_env(cfg.eval_env_id, cfg.eval_env_kwargs, cfg.residual)
        obs, _ = env.reset(seed=seed)
        if hasattr(model, "reset"):  # a classic controller: forget the previous episode
            model.reset()
        done, ret, err, n_open, steps = False, 0.0, 0.0, 0, 0
        state, start = None, np.ones(1, dtype=bool)  # recurrent policies carry a state
        while not done:
            o = vecnorm.normalize_obs(obs) if vecnorm is not None else obs
            action, state = model.predict(o, state, start, deterministic=True)
            start = np.zeros(1, dtype=bool)
            obs, reward, terminated, truncated, info = env.step(action)
            ret += reward
            err += abs(info["reward_terms"]["tracking_error"])
            n_open += info["openings"]["supply"] + info["openings"]["exhaust"]
            steps += 1
            done = terminated or truncated
        env.close()
        returns.append(ret)
        errors.append(err / max(steps, 1))
        openings.append(n_open)
    return {
        "return_mean": float(np.mean(returns)),
        "return_std": float(np.std(returns)),
        "error_weighted_mean": float(np.mean(errors)),
        "openings_mean": float(np.mean(openings)),
    }


def plot_learning_curve(
    rows: list[dict[str, float]], path: Path, title: str, baselines: dict[str, float] | None = None
) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps = [r["timesteps"] for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.errorbar(
        steps,
        [r["return_mean"] for r in rows],
        yerr=[r["return_std"] for r in rows],
        marker="o",
        capsize=3,
        label="agent (held-out seeds)",
    )
    for i, (name, level) in enumerate((baselines or {}).items()):
        ax.axhline(level, ls="--", color=f"C{i + 1}", label=name)
    ax.set_xlabel("environment steps")
    ax.set_ylabel("episode return")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    savefig(fig, path, dpi=110)
    plt.close(fig)


def save_model(model: Any, path: Path) -> None:
    """``model.save(path)`` atomically (``path`` ends in ``.zip``)."""
    with atomic_path(path) as tmp:
        model.save(tmp)


def _plant_version(cfg: TrainConfig) -> str:
    """The plant version of the training env: the registered ID's, or ``params`` if given."""
    params = cfg.env_kwargs.get("params")
    if isinstance(params, str) and params in ("v0", "v1"):
        return params
    if params is not None:
        return f"custom ({params!r})" if isinstance(params, str) else "custom"
    return cfg.env_id.rsplit("-", 1)[-1]


def check_envs(cfg: TrainConfig) -> None:
    """Build the training and the evaluation env once, so that a bad env ID or option fails
    before training starts.

    Raises:
        UserError: naming the config field.
    """
    import gymnasium as gym

    train_fields = [("env_id/env_kwargs", cfg.env_id, cfg.env_kwargs)]
    if cfg.env_groups is not None:
        train_fields = [
            (f"env_groups[{j}].env_kwargs", cfg.env_id, kwargs)
            for j, kwargs in enumerate(cfg.sub_env_kwargs())
        ]
    for field_name, env_id, kwargs in (
        *train_fields,
        ("eval_env_id/eval_env_kwargs", cfg.eval_env_id, cfg.eval_env_kwargs),
    ):
        with user_input(f"TrainConfig.{field_name}", (gym.error.Error,)):
            make_env(env_id, kwargs, cfg.residual).close()


def train(cfg: TrainConfig) -> Path:
    """Run one training; returns the run folder."""
    revision = git_revision()  # at the start: a long run can outlive a commit
    import stable_baselines3
    import torch
    from stable_baselines3 import PPO, SAC
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecNormalize

    import pneumo_env  # noqa: F401

    if cfg.residual is not None:  # train on, and record, every field of the base's config
        from agents.residual import ResidualConfig

        cfg = dataclasses.replace(cfg, residual=ResidualConfig.from_dict(cfg.residual).frozen())
    run_dir = ensure_writable_dir(Path(cfg.out_dir) / cfg.name, "run folder")
    (run_dir / "checkpoints").mkdir(parents=True, exist_ok=True)
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(1)  # reproducible and fair on a 2-core machine

    # --- environments: training envs seeded seed, seed+1, ...; evaluation on held-out seeds
    if cfg.vec_env == "native":
        from stable_baselines3.common.vec_env import VecMonitor

        from agents.vec_env import GroupedVecEnv, NativeVecEnv

        natives = [
            NativeVecEnv(cfg.env_id, n, kwargs)
            for n, kwargs in zip(cfg.group_sizes(), cfg.sub_env_kwargs(), strict=True)
        ]
        venv = VecMonitor(natives[0] if cfg.env_groups is None else GroupedVecEnv(natives))
        venv.seed(cfg.seed)
    elif cfg.env_groups is None:
        venv = make_vec_env(
            lambda: make_env(cfg.env_id, cfg.env_kwargs, cfg.residual),
            n_envs=cfg.n_envs,
            seed=cfg.seed,
            vec_env_cls=DummyVecEnv if cfg.vec_env == "dummy" else SubprocVecEnv,
        )
    else:  # one env function per sub-env, group after group; seeded as make_vec_env seeds
        fns = [
            (lambda kw=kwargs: Monitor(make_env(cfg.env_id, kw, cfg.residual)))
            for n, kwargs in zip(cfg.group_sizes(), cfg.sub_env_kwargs(), strict=True)
            for _ in range(n)
        ]
        venv = (DummyVecEnv if cfg.vec_env == "dummy" else SubprocVecEnv)(fns)
        venv.seed(cfg.seed)
    if max(cfg.anchor_weights()) > 0.0:  # outside (Vec)Monitor: episodes keep the env reward
        from agents.anchor import AnchorVecEnv

        anchor = PPO.load(cfg.init_from, device="cpu").policy
        inputs = int(anchor.observation_space.shape[0]) if cfg.init_widen else None
        venv = AnchorVecEnv(venv, anchor, cfg.anchor_weights(), inputs)  # widened: its own entries
    if cfg.normalize_obs:
        venv = VecNormalize(venv, norm_obs=True, norm_reward=False)

    # --- the agent
    policy: Any = "MlpPolicy"
    policy_kwargs = dict(cfg.policy_kwargs)
    if cfg.algo == "recurrent_ppo":
        from sb3_contrib import RecurrentPPO

        algo_cls, policy = RecurrentPPO, "MlpLstmPolicy"
    else:
        algo_cls = {"ppo": PPO, "sac": SAC}[cfg.algo]
    if cfg.asymmetric_critic:
        from agents.asymmetric import AsymmetricPolicy, actor_mask

        policy = AsymmetricPolicy
        size = int(venv.observation_space.shape[0])  # the residual wrapper appends entries
        policy_kwargs["actor_mask"] = actor_mask(cfg.env_kwargs, size).tolist()
    if cfg.init_from is not None and cfg.init_widen:
        from agents.widen import widened_model
        from pneumo_env.envs.observation import ObservationLayout

        refs = ObservationLayout.from_env_kwargs(cfg.env_kwargs).reference_history_slice
        model = widened_model(
            cfg.init_from,
            algo_cls,
            venv,
            reference_history=list(range(refs.start, refs.stop)),
            seed=cfg.seed,
            device="cpu",
            verbose=0,
            tensorboard_log=str(run_dir / "tb"),
            **sb3_algo_kwargs(cfg),
        )
    elif cfg.init_from is not None:
        model = algo_cls.load(
            cfg.init_from,
            env=venv,
            device="cpu",
            seed=cfg.seed,
            tensorboard_log=str(run_dir / "tb"),
            custom_objects=sb3_algo_kwargs(cfg),
        )
    else:
        model = None
    if model is not None and cfg.init_log_std is not None:
        with torch.no_grad():
            model.policy.log_std.fill_(cfg.init_log_std)
    model = model or algo_cls(
        policy,
        venv,
        seed=cfg.seed,
        device="cpu",
        verbose=0,
        tensorboard_log=str(run_dir / "tb"),
        policy_kwargs=policy_kwargs or None,
        **sb3_algo_kwargs(cfg),
    )

    # --- periodic held-out evaluation, best model and checkpoints
    rows: list[dict[str, float]] = []

    class EvalAndCheckpoint(BaseCallback):
        def __init__(self) -> None:
            super().__init__()
            self.next_eval = cfg.eval_every
            self.next_ckpt = cfg.checkpoint_every or None
            self.best = -np.inf
            self.t0 = time.perf_counter()

        def _on_training_start(self) -> None:
            self._evaluate()  # the untrained policy: where the learning curve starts

        def _on_step(self) -> bool:
            if self.num_timesteps >= self.next_eval:
                self.next_eval += cfg.eval_every
                self._evaluate()
            if self.next_ckpt and self.num_timesteps >= self.next_ckpt:
                self.next_ckpt += cfg.checkpoint_every
                save_model(self.model, run_dir / "checkpoints" / f"step_{self.num_timesteps}.zip")
            return True

        def _evaluate(self) -> None:
            vecnorm = venv if cfg.normalize_obs else None
            res = evaluate(self.model, cfg, vecnorm)
            res.update(timesteps=self.num_timesteps, wall_s=round(time.perf_counter() - self.t0, 1))
            rows.append(res)
            for key, value in res.items():
                self.logger.record(f"eval/{key}", value)
            if res["return_mean"] > self.best:
                self.best = res["return_mean"]
                save_model(self.model, run_dir / "best_model.zip")

    callback = EvalAndCheckpoint()
    t0 = time.perf_counter()
    model.learn(
        total_timesteps=cfg.total_timesteps, callback=callback, progress_bar=cfg.progress_bar
    )
    if not rows or rows[-1]["timesteps"] != model.num_timesteps:
        callback._evaluate()
    wall = time.perf_counter() - t0

    # --- outputs
    save_model(model, run_dir / "model.zip")
    if cfg.normalize_obs:
        with atomic_path(run_dir / "vecnormalize.pkl") as tmp:
            venv.save(str(tmp))
    keys = [
        "timesteps",
        "wall_s",
        "return_mean",
        "return_std",
        "error_weighted_mean",
        "openings_mean",
    ]
    lines = [",".join(keys)] + [",".join(str(r[k]) for k in keys) for r in rows]
    write_text(run_dir / "learning_curve.csv", "\n".join(lines) + "\n")
    plot_learning_curve(rows, run_dir / "learning_curve.png", f"{cfg.algo.upper()} on {cfg.env_id}")
    resolved = dataclasses.asdict(cfg)
    resolved["_provenance"] = {
        "plant_version": _plant_version(cfg),
        "package_version": package_version(),
        "git_revision": revision,
        "train_wall_s": round(wall, 1),
        "num_timesteps": int(model.num_timesteps),
        "stable_baselines3": str(stable_baselines3.__version__),
        "torch": str(torch.__version__),
        "numpy": str(np.__version__),
    }
    write_text(run_dir / "config.yaml", yaml.safe_dump(resolved, sort_keys=False))
    write_text(run_dir / "final_eval.json", json.dumps(rows[-1], indent=2))
    venv.close()
    return run_dir


@cli_main("python -m agents.train")
def main(argv: list[str] | None = None) -> int:
    """Entry point: a user error is one stderr line and exit code 2."""
    parser = ArgumentParser(prog="python -m agents.train", description=__doc__.splitlines()[0])
    parser.add_argument("--config", required=True, type=Path, help="YAML file of TrainConfig")
    parser.add_argument(
        "--set",
        nargs="*",
        default=[],
        metavar="KEY=VALUE",
        help="override top-level config fields (YAML values)",
    )
    args = parser.parse_args(argv)
    cfg = TrainConfig.from_yaml(args.config, args.set)
    check_envs(cfg)
    ensure_writable_dir(Path(cfg.out_dir) / cfg.name, "run folder")
    run_dir = train(cfg)
    print(f"run written to {run_dir}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
