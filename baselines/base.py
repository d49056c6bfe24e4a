"""What every classic controller shares: SB3's ``predict`` over single or batched observations.

A controller sees only the env's observation (``PneumoActuatorEnv`` signed action mode) and
reads it through the env's :class:`~pneumo_env.envs.observation.ObservationLayout`: the
measured position ``y``, the reference ``r``, the error ``e = r − y`` (fractions of stroke)
and, for the controllers that need it, the coil-resistance pair (``include_coil_resistance``).
:meth:`ClassicController.bind` takes the layout and the PWM period (the sample time T_S of
(6.4)) from the env the controller runs on; unbound, it assumes the layout of its own
``env_kwargs`` and the nominal plant's period.

The output is the signed duty ``u`` of (6.1)-(6.2): ``u > 0`` drives the supply valve,
``u < 0`` the exhaust valve. Controllers run once per PWM period (T_S = 20 ms).

Batches: ``predict`` takes one observation or an (n, obs_dim) batch (a vector env's
observation) and computes all rows in one call: each controller's per-row state (integrator
sums, previous errors and duties) is one float64 array of shape (n, k), and its update is a
numba kernel over the rows (the fuzzy-I's exact inference is numpy over the batch). The
result of every row is bit for bit what that row alone gives; ``episode_start`` resets
exactly the flagged rows.
"""

from __future__ import annotations

import dataclasses
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
from numba import njit

from pneumo_env.envs.observation import ObservationLayout
from pneumo_env.loading import from_mapping, read_mapping
from pneumo_env.params import plant_params
from pneumo_env.validation import check_range


def check_field(owner: str, name: str, value: float, lo: float, hi: float) -> None:
    """Raise ValueError naming ``owner.name``, its value and the allowed range ``[lo, hi]``
    (:func:`pneumo_env.validation.check_range`)."""
    check_range(owner, name, value, lo, hi)


@njit(cache=True, error_model="numpy")
def clip_duty(u: float) -> float:
    """Saturate a signed duty to [−1, 1] (a NaN passes through)."""
    return -1.0 if u < -1.0 else (1.0 if u > 1.0 else u)


def config_from_dict(cls: type, data: dict[str, Any]) -> Any:
    """A (nested) frozen config dataclass from a mapping (:func:`pneumo_env.loading.from_mapping`).

    Raises:
        ValueError: an unknown key (the message lists the valid ones), a value of the wrong
            type or out of range.
    """
    return from_mapping(cls, data)


def load_yaml(path: str | Path | Traversable) -> dict[str, Any]:
    """The mapping in a controller's YAML config file or package resource (errors name it)."""
    if not isinstance(path, (str, Path)):  # an importlib.resources file of an installed package
        path = Path(str(path))
    return read_mapping(path, "controller config")


class ClassicController:
    """Base class: per-row state, ``reset`` and SB3's ``predict`` over a batch.

    Subclasses name their per-row state in :attr:`state_columns` (one float64 column each;
    :meth:`_initial_state` gives a fresh row, zeros unless overridden) and implement
    :meth:`_act_batch` (one PWM period of every row: update the state, write the clipped
    signed duty).
    """

    name: ClassVar[str] = "classic"
    env_kwargs: ClassVar[dict[str, Any]] = {}
    """Env keyword arguments the controller needs (e.g. extra observation entries)."""
    state_columns: ClassVar[tuple[str, ...]] = ()
    """Names of the per-row state columns."""

    def __init__(self, config: Any) -> None:
        self.config = config
        self._state: np.ndarray | None = None
        """(n, len(state_columns)) float64: every row's state, None until the first predict."""
        self._initial = self._initial_state()
        self.layout = ObservationLayout.from_env_kwargs(self.env_kwargs)
        """Where the controller finds its inputs in the observation (see :meth:`bind`)."""
        self.sample_time_s = plant_params().period_s
        """T_S of (6.4) [s]: one PWM period of the env (see :meth:`bind`)."""

    def bind(self, env: Any) -> ClassicController:
        """Read observations of ``env`` (a single or vector env, wrapped or not): take its
        observation layout and PWM period. Returns ``self``.

        Raises:
            ValueError: the env does not observe what the controller needs.
        """
        base = getattr(env, "unwrapped", env)
        layout = base.observation_layout
        for name, value in self.env_kwargs.items():
            if name == "include_coil_resistance" and value and not layout.include_coil_resistance:
                raise ValueError(
                    f"{self.name} needs include_coil_resistance=True in the env it controls"
                )
        return self.use(layout, base.base_params.period_s)

    def use(self, layout: ObservationLayout, sample_time_s: float) -> ClassicController:
        """Read observations of ``layout`` at sample time ``sample_time_s`` [s]; returns self."""
        if layout.action_dim != 1:
            raise ValueError(
                f"{self.name} outputs a signed duty: the env needs action_mode='signed'"
            )
        self.layout = layout
        self.sample_time_s = float(sample_time_s)
        return self

    def _initial_state(self) -> np.ndarray:
        """A fresh row of the state (float64, one entry per :attr:`state_columns`)."""
        return np.zeros(len(self.state_columns))

    def _act_batch(
        self, obs: np.ndarray, state: np.ndarray, starts: np.ndarray, out: np.ndarray
    ) -> None:
        """One PWM period of every row.

        Args:
            obs: (n, obs_dim) observations, float32 or float64.
            state: (n, k) per-row state, updated in place.
            starts: (n,) bool, rows whose state must be reset first.
            out: (n, 1) float32, receives the clipped signed duties.
        """
        raise NotImplementedError

    def reset(self) -> None:
        """Forget every environment's memory (integrator sums, previous errors)."""
        self._state = None

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = True,
    ) -> tuple[np.ndarray, Any]:
        """SB3-style ``predict``: signed duty for obs of shape (obs_dim,) or (n, obs_dim).

        Args:
            observation: env observation(s).
            state: ignored (returned unchanged); the memory lives in the controller.
            episode_start: bool per environment (n entries); True resets that row's memory.
                A batch of a new size starts every row afresh.
            deterministic: ignored (the controllers are deterministic).

        Returns:
            ``(action, state)``; action float32 of shape (1,) or (n, 1).

        Raises:
            ValueError: ``episode_start`` does not have one entry per row.
        """
        obs = np.asarray(observation)
        if obs.dtype != np.float32 and obs.dtype != np.float64:
            obs = obs.astype(np.float64)
        single = obs.ndim == 1
        batch = obs.reshape(1, -1) if single else obs
        n = batch.shape[0]
        if self._state is None or self._state.shape[0] != n:
            self._state = np.tile(self._initial, (n, 1))
        if episode_start is None:
            starts = np.zeros(n, dtype=np.bool_)
        else:
            starts = np.asarray(episode_start, dtype=np.bool_).reshape(-1)
            if starts.shape[0] != n:
                raise ValueError(
                    f"episode_start has {starts.shape[0]} entries for {n} observation rows"
                )
        out = np.empty((n, 1), dtype=np.float32)
        self._act_batch(batch, self._state, starts, out)
        return (out[0] if single else out), state

    def describe(self) -> dict[str, Any]:
        """Name and config as plain data (for the files written beside evaluation results)."""
        return {"controller": self.name, "config": dataclasses.asdict(self.config)}


@njit(cache=True, error_model="numpy")
def reset_rows(state, starts, initial):
    """Rows of ``state`` flagged in ``starts`` back to ``initial`` (episode starts)."""
    for r in range(state.shape[0]):
        if starts[r]:
            for j in range(state.shape[1]):
                state[r, j] = initial[j]
