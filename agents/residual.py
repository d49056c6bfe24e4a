"""Residual RL: the agent learns a correction on top of a classic controller.

The applied signed duty is

    u = clip(u_base + scale · a, −1, 1)

with ``u_base`` the duty the base controller (default P + feedforward, thesis 6.6) computes
from the same observation and ``a ∈ [−1, 1]`` the agent's action. The agent observes the
env's observation with ``u_base`` appended, so at ``a = 0`` the pair *is* the baseline: a
policy whose mean output starts near zero (SB3's PPO initialises its action layer with gain
0.01) starts at the baseline's performance and only has to learn where to deviate.

:class:`ResidualWrapper` is the training env (a Gymnasium wrapper); :class:`ResidualPolicy`
is the same composition as a policy of the evaluation harness (it sees the plain env's
observation, runs the base controller and the trained model, and returns ``u``). Both use
:func:`augment` and :func:`combine`, so training and evaluation cannot drift apart.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from pneumo_env.envs.observation import ObservationLayout
from pneumo_env.loading import from_mapping
from pneumo_env.validation import check_choice, check_mapping, check_range


@dataclass(frozen=True)
class ResidualConfig:
    """Which controller the agent corrects, and by how much it may."""

    base: str = "p_feedforward"
    """Base controller, a name of :data:`baselines.CONTROLLERS` (not ``oracle``)."""
    scale: float = 0.3
    """Largest correction [signed duty]: ``u = u_base + scale · a`` with ``|a| <= 1``."""
    base_config: dict[str, Any] | None = None
    """Config of the base controller (every field, as written by :meth:`frozen`); None: its
    tuned ``baselines/configs/<base>.yaml`` as of now. Training writes the frozen form into
    the run's ``config.yaml``, so a later retune does not change a trained agent."""
    error_gain: float = 0.0
    """If > 0, the agent also observes ``tanh(error_gain · (r − y_k))`` for the current and
    each history measurement ``y_k`` [-]: the error magnified to the scale of the inputs.
    The tracking errors that matter (0.1-1 % of stroke) are otherwise 1e-3 of the input
    range, too small for an MLP to resolve. 0: off."""

    def __post_init__(self) -> None:
        from baselines import CONTROLLERS

        valid = sorted(set(CONTROLLERS) - {"oracle"})
        check_choice("ResidualConfig", "base", self.base, valid)
        check_range("ResidualConfig", "scale", self.scale, 0.0, 2.0, lo_open=True)
        check_range("ResidualConfig", "error_gain", self.error_gain, 0.0, 1e4)
        if self.base_config is not None:
            check_mapping("ResidualConfig", "base_config", self.base_config)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> ResidualConfig:
        """Build from a mapping (:func:`pneumo_env.loading.from_mapping`).

        Raises:
            UserError: (a ``ValueError``) an unknown key (the message lists the valid ones),
                a value of the wrong type or out of range.
        """
        return from_mapping(cls, data)

    def make_base(self) -> Any:
        from baselines import make_policy

        return make_policy(self.base, self.base_config)

    def frozen(self) -> dict[str, Any]:
        """This config as a plain mapping with ``base_config`` resolved to every field of
        the base controller's config (YAML-safe: tuples become lists)."""
        from baselines import make_config

        base = dataclasses.asdict(make_config(self.base, self.base_config))
        return {**_plain(dataclasses.asdict(self)), "base_config": _plain(base)}


def _plain(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def augment(
    obs: np.ndarray, u_base: np.ndarray, layout: ObservationLayout, error_gain: float = 0.0
) -> np.ndarray:
    """The agent's observation: the env's observation(s), the base duty and, with
    ``error_gain > 0``, the magnified errors ``tanh(g·(r − y))`` of the current measurement
    and of the past ones of the env's position history (``layout.position_history``)."""
    obs = np.asarray(obs, dtype=np.float32)
    u = np.asarray(u_base, dtype=np.float32).reshape(*obs.shape[:-1], 1)
    parts = [obs, u]
    if error_gain > 0.0:
        r = obs[..., layout.reference, None]
        now = obs[..., layout.position, None]
        y = np.concatenate([now, obs[..., layout.position_history]], -1)
        parts.append(np.tanh(error_gain * (r - y)).astype(np.float32))
    return np.concatenate(parts, axis=-1)


def extra_inputs(config: ResidualConfig, layout: ObservationLayout) -> int:
    """Entries :func:`augment` appends to the env's observation: the base duty and, with
    ``error_gain > 0``, the magnified errors of the current and each past measurement."""
    return 1 + (1 + layout.history if config.error_gain > 0 else 0)


def combine(u_base: np.ndarray, action: np.ndarray, scale: float) -> np.ndarray:
    """Applied duty ``clip(u_base + scale · clip(a, −1, 1), −1, 1)`` as float32."""
    a = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0)
    u = np.asarray(u_base, dtype=np.float64).reshape(a.shape) + scale * a
    return np.clip(u, -1.0, 1.0).astype(np.float32)


class ResidualWrapper(gym.Wrapper, gym.utils.RecordConstructorArgs):
    """Residual-action wrapper around a signed-action ``PneumoActuatorEnv``.

    Args:
        env: the env (``action_mode="signed"``; the base controller's ``env_kwargs``, e.g.
            ``include_coil_resistance``, must have been passed to it).
        config: :class:`ResidualConfig` or a mapping of its fields.

    ``info["base_action"]`` and ``info["residual_action"]`` hold the two parts of each step's
    duty.
    """

    def __init__(self, env: gym.Env, config: ResidualConfig | dict[str, Any] | None = None):
        gym.utils.RecordConstructorArgs.__init__(self, config=config)
        super().__init__(env)
        if config is None:
            config = ResidualConfig()
        elif isinstance(config, dict):
            config = ResidualConfig.from_dict(config)
        self.config = config
        if env.action_space.shape != (1,):
            raise ValueError(
                f"ResidualWrapper needs the signed action (shape (1,)), got "
                f"{env.action_space.shape}"
            )
        self.base = config.make_base().bind(env)  # raises if the env lacks what it needs
        self._layout = env.unwrapped.observation_layout
        extra = extra_inputs(config, self._layout)
        low = np.append(env.observation_space.low, [-1.0] * extra).astype(np.float32)
        high = np.append(env.observation_space.high, [1.0] * extra).astype(np.float32)
        self.observation_space = spaces.Box(low, high, dtype=np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, (1,), dtype=np.float32)
        self._u_base = np.zeros(1, dtype=np.float32)

    def _observe(self, obs: np.ndarray, start: bool) -> np.ndarray:
        self._u_base, _ = self.base.predict(obs, None, np.array([start]), True)
        return augment(obs, self._u_base, self._layout, self.config.error_gain)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        self.base.reset()
        return self._observe(obs, True), info

    def step(self, action):
        a = np.asarray(action, dtype=np.float64)
        if np.isnan(a).any():
            raise ValueError(f"action={action!r} contains NaN")
        u_base = self._u_base
        u = combine(u_base, a, self.config.scale)
        obs, reward, terminated, truncated, info = self.env.step(u)
        info["base_action"] = float(u_base[0])
        info["residual_action"] = float(u[0] - u_base[0])
        return self._observe(obs, False), reward, terminated, truncated, info


class BatchedResidual:
    """The residual composition on a batch of envs stepped together, for imitation
    (:mod:`agents.imitate`): the expert's duty becomes the residual label, the student's
    residual becomes a duty.

    Args:
        config: the :class:`ResidualConfig`.
        env: the vector env (its ``observation_layout`` and PWM period bind the base).

    Per step, in order: :meth:`observe` on the step's raw observation (the base controller
    computes its duty, as :class:`ResidualWrapper` does), then :meth:`label` / :meth:`apply`
    (which use that duty), then, after the env's step, :meth:`ended` with its dones (so the
    base starts those rows afresh on the next observation, the first of a new episode).
    With ``scale = 2`` every duty in [−1, 1] is a residual in [−1, 1] away from every base
    duty, so ``apply(label(u)) == u`` (to float32): the student can represent its teacher.
    """

    def __init__(self, config: ResidualConfig, env: Any) -> None:
        self.config = config
        self.base = config.make_base().bind(env)
        self._layout = getattr(env, "unwrapped", env).observation_layout
        self.extra_inputs = extra_inputs(config, self._layout)
        """Entries :func:`augment` appends to the env's observation."""
        self._u_base: np.ndarray | None = None
        self._starts: np.ndarray | None = None  # None: the first batch starts every row

    def observe(self, obs: np.ndarray) -> np.ndarray:
        """The agent's observations (:func:`augment`) of the raw ``obs`` (n, obs_dim)."""
        starts = np.ones(len(obs), np.bool_) if self._starts is None else self._starts
        u_base, _ = self.base.predict(obs, None, starts, True)
        self._u_base = np.asarray(u_base, dtype=np.float64).reshape(len(obs), 1)
        self._starts = np.zeros(len(obs), np.bool_)
        return augment(obs, self._u_base, self._layout, self.config.error_gain)

    def ended(self, dones: np.ndarray) -> None:
        """The rows whose episode ended at this step (same-step autoreset: their next
        observation is a new episode's first)."""
        self._starts = np.asarray(dones, dtype=np.bool_).copy()

    def label(self, duty: np.ndarray) -> np.ndarray:
        """(n, 1) residual actions ``clip((duty − u_base) / scale, −1, 1)``."""
        a = (np.asarray(duty, dtype=np.float64).reshape(-1, 1) - self._u_base) / self.config.scale
        return np.clip(a, -1.0, 1.0)

    def apply(self, action: np.ndarray, rows: np.ndarray | None = None) -> np.ndarray:
        """(m, 1) duties of the residual ``action`` (m, 1) on the rows ``rows`` (bool mask;
        None: all) of this step's batch (:func:`combine`)."""
        u_base = self._u_base if rows is None else self._u_base[rows]
        return combine(u_base, np.asarray(action).reshape(-1, 1), self.config.scale)


class ResidualPolicy:
    """A trained residual agent plus its base controller, as one harness policy.

    Args:
        model: object with SB3's ``predict`` trained on :class:`ResidualWrapper` observations.
        config: the :class:`ResidualConfig` it was trained with.
        env_kwargs: the observation options of its training env (``history``, ...).
    """

    def __init__(
        self, model: Any, config: ResidualConfig, env_kwargs: dict[str, Any] | None = None
    ) -> None:
        self.model = model
        self.config = config
        self.base = config.make_base()
        self.env_kwargs: dict[str, Any] = {
            **(env_kwargs or {}),
            **getattr(self.base, "env_kwargs", {}),
        }
        self._layout = ObservationLayout.from_env_kwargs(self.env_kwargs)
        self.base.use(self._layout, self.base.sample_time_s)

    def bind(self, env: Any) -> ResidualPolicy:
        """Read observations of ``env`` (its layout must be the training env's)."""
        layout = getattr(env, "unwrapped", env).observation_layout
        if layout != self._layout:
            raise ValueError(
                f"the env's observation layout {layout} is not the agent's {self._layout}"
            )
        self.base.bind(env)
        return self

    def reset(self) -> None:
        self.base.reset()

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        obs = np.asarray(obs, dtype=np.float32)
        u_base, _ = self.base.predict(obs, None, episode_start, True)
        x = augment(obs, u_base, self._layout, self.config.error_gain)
        a, state = self.model.predict(x, state, episode_start, deterministic)
        return combine(u_base, a, self.config.scale), state
