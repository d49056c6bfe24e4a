"""The env's options: one frozen dataclass holds every keyword argument and its default.

``PneumoActuatorEnv(**kwargs)`` and ``PneumoActuatorVectorEnv(num_envs, **kwargs)`` both build
an :class:`EnvOptions` from their keyword arguments, so each default lives here once and an
unknown keyword raises ``TypeError``. Values are type-checked at this boundary: a string is
not a boolean, ``np.int64(4)`` is an integer, and every number must be finite.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from pneumo_env.params import LATEST_PLANT_VERSION, PLANT_VERSIONS, PlantParams, plant_params
from pneumo_env.reward import RewardWeights

ACTION_MODES = ("signed", "two_channel")
MAX_EPISODE_STEPS = 4_320_000
"""Longest episode [steps]: 24 h at 50 Hz. The reference is generated whole at reset
(8 bytes a step: 35 MB at this limit), so longer episodes are rejected instead of exhausting
memory; run several episodes for longer experiments."""
MAX_HISTORY = 1000
"""Longest observed history [steps] (20 s at 50 Hz)."""
MAX_IDENTIFICATION_WINDOW = 30000
"""Longest identification-filter window [steps] (10 min at 50 Hz)."""


def _bool(name: str, value: Any) -> bool:
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise TypeError(f"{name}={value!r} must be a bool (True or False), got {type(value).__name__}")


def _int(name: str, value: Any, lo: int, hi: int) -> int:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name}={value!r} must be an int in [{lo}, {hi}]")
    if not lo <= int(value) <= hi:
        raise ValueError(f"{name}={value!r} is outside the allowed range [{lo}, {hi}]")
    return int(value)


def _float(name: str, value: Any, lo: float, hi: float) -> float:
    ok = isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(
        value, (bool, np.bool_)
    )
    if not ok:
        raise TypeError(f"{name}={value!r} must be a number in [{lo}, {hi}]")
    v = float(value)
    if not (math.isfinite(v) and lo <= v <= hi):
        raise ValueError(f"{name}={value!r} is outside the allowed range [{lo}, {hi}]")
    return v


def resolve_params(params: PlantParams | str | Path | dict | None) -> PlantParams:
    """PlantParams from None (latest nominal), an instance, a version name, a mapping or YAML.

    Raises:
        ValueError: unknown version, bad mapping or file.
    """
    if params is None:
        return plant_params(LATEST_PLANT_VERSION)
    if isinstance(params, PlantParams):
        return params
    if isinstance(params, dict):
        return PlantParams.from_dict(params)
    if isinstance(params, str) and params in PLANT_VERSIONS:
        return plant_params(params)
    if isinstance(params, (str, Path)):
        path = Path(params)
        if not path.is_file():
            if path.suffix.lower() in (".yaml", ".yml"):
                raise FileNotFoundError(f"params={str(params)!r}: no such parameter file")
            raise ValueError(
                f"params={str(params)!r} is neither a plant version {list(PLANT_VERSIONS)} "
                "nor a YAML parameter file"
            )
        return PlantParams.from_yaml(path)
    raise TypeError(
        f"params={params!r} must be a PlantParams, a plant version {list(PLANT_VERSIONS)}, "
        "a mapping or a YAML path"
    )


@dataclass(frozen=True, slots=True)
class EnvOptions:
    """Every option of the env, validated (see the env's docstring for the manual)."""

    params: Any = None
    """Base plant: :class:`~pneumo_env.params.PlantParams`, version name, mapping or YAML."""
    reference: Any = "random_steps"
    """Reference generator, name or mapping (:func:`~pneumo_env.references.make_reference`)."""
    randomization: Any = None
    """Domain randomisation: config, mapping, name or YAML path (default off)."""
    episode_steps: int = 500
    """Length of the generated reference [steps]."""
    initial_position: tuple[float, float] = (0.0, 1.0)
    """(low, high) of the start position [fraction of stroke]."""
    action_mode: str = "signed"
    """``"signed"`` (one signed duty) or ``"two_channel"`` (both duties)."""
    sensor_noise_std: float = 0.0
    """Std of the position sensor's Gaussian noise [fraction of stroke]."""
    quantization_step: float = 0.0
    """Quantisation step of the position sensor [fraction of stroke] (0: none)."""
    include_coil_resistance: bool = False
    """Observe both coils' resistance / R_0, measured once per episode (5.2)."""
    history: int = 0
    """Past measured positions and actions observed [steps]."""
    privileged: bool = False
    """Observe the 7 true plant states (for an asymmetric critic)."""
    reference_history: int = 0
    """Past references observed [steps] (r_{t−1} … r_{t−h_r}; their differences are the
    reference's rate)."""
    include_supply_pressure: bool = False
    """Observe the supply gauge pressure / its nominal value, read once per episode. Not an
    input of the thesis's controllers (chapter 6 uses the position and, for (5.2), the coil
    resistance); a truck's air-tank pressure sensor could give it. The reading is exact (no
    noise is drawn, so the episode's random stream is the same with and without it)."""
    identification_window: int = 0
    """Window W [steps] of the long-window identification filter whose 5 entries are then
    observed (0: off; :func:`pneumo_env.envs.kernels.update_identification`). Built from the
    ECU's own duties, position readings and set-points only; it draws nothing."""
    error_weight: float = 1.0
    """w_err of the reward (:mod:`pneumo_env.reward`)."""
    opening_weight: float = 0.05
    """w_open of the reward."""
    duty_weight: float = 0.01
    """w_duty of the reward."""
    squared_error: bool = False
    """Charge e² instead of |e| in the reward."""

    def __post_init__(self) -> None:
        from pneumo_env.randomization import make_randomization
        from pneumo_env.references import make_reference

        set_ = object.__setattr__
        set_(self, "params", resolve_params(self.params))
        set_(self, "reference", make_reference(self.reference))
        set_(self, "randomization", make_randomization(self.randomization))
        set_(self, "episode_steps", _int("episode_steps", self.episode_steps, 1, MAX_EPISODE_STEPS))
        if self.action_mode not in ACTION_MODES:
            raise ValueError(f"action_mode={self.action_mode!r} must be one of {ACTION_MODES}")
        try:
            lo, hi = self.initial_position
        except (TypeError, ValueError):
            raise TypeError(
                f"initial_position={self.initial_position!r} must be a (low, high) pair"
            ) from None
        lo = _float("initial_position[0]", lo, 0.0, 1.0)
        hi = _float("initial_position[1]", hi, 0.0, 1.0)
        if lo > hi:
            raise ValueError(f"initial_position={self.initial_position!r} needs low <= high")
        set_(self, "initial_position", (lo, hi))
        for name in ("sensor_noise_std", "quantization_step"):
            set_(self, name, _float(name, getattr(self, name), 0.0, 1.0))
        for name in (
            "include_coil_resistance",
            "privileged",
            "squared_error",
            "include_supply_pressure",
        ):
            set_(self, name, _bool(name, getattr(self, name)))
        set_(self, "history", _int("history", self.history, 0, MAX_HISTORY))
        set_(
            self,
            "reference_history",
            _int("reference_history", self.reference_history, 0, MAX_HISTORY),
        )
        set_(
            self,
            "identification_window",
            _int("identification_window", self.identification_window, 0, MAX_IDENTIFICATION_WINDOW),
        )
        for name in ("error_weight", "opening_weight", "duty_weight"):
            set_(self, name, _float(name, getattr(self, name), 0.0, math.inf))
        _ = self.weights  # RewardWeights validates the weights' range

    @property
    def weights(self) -> RewardWeights:
        return RewardWeights(
            self.error_weight, self.opening_weight, self.duty_weight, self.squared_error
        )

    @property
    def action_dim(self) -> int:
        return 1 if self.action_mode == "signed" else 2
