"""Classic controllers of the thesis (chapter 6) and beyond (7.2), as SB3-style policies.

=========================  ==============================================  ==============
name                       controller                                      thesis
=========================  ==============================================  ==============
``pid``                    discrete PID, per-valve gains, special I-part   6.3, (6.4)
``fuzzy_i``                six-rule fuzzy controller + I-part, map/exact    6.4, (6.6)-(6.16)
``p_feedforward``          P + feedforward from position                    6.6
``gain_scheduled``         P(y) + feedforward from position                 7.2
``resistance_feedforward`` P(y) + feedforward from position and R_coil      5.2, Fig. 5.4, 7.2
``oracle``                 lookahead on the true plant (privileged)         --
=========================  ==============================================  ==============

``make_policy(name, config)`` builds one from a config dataclass, a mapping, a YAML path or
(None) the tuned file ``configs/baselines/<name>.yaml`` if it exists, else the defaults.
A config loaded from YAML says which nominal plant it was tuned for (``plant_version``); one
tuned for another plant than the latest, or saying none, makes it warn with a
:class:`PlantVersionWarning` (:func:`check_plant_version`).
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any

from baselines.base import ClassicController, config_from_dict, load_yaml
from baselines.fuzzy import FuzzyConfig, FuzzyIController
from baselines.gain_scheduled import GainScheduledConfig, GainScheduledController
from baselines.oracle import OracleConfig, OracleController
from baselines.p_feedforward import PFeedforwardConfig, PFeedforwardController
from baselines.pid import PIDConfig, PIDController
from baselines.resistance_feedforward import (
    ResistanceFeedforwardConfig,
    ResistanceFeedforwardController,
)
from pneumo_env.params import LATEST_PLANT_VERSION

CONTROLLERS: dict[str, tuple[type, type]] = {
    "pid": (PIDController, PIDConfig),
    "fuzzy_i": (FuzzyIController, FuzzyConfig),
    "p_feedforward": (PFeedforwardController, PFeedforwardConfig),
    "gain_scheduled": (GainScheduledController, GainScheduledConfig),
    "resistance_feedforward": (ResistanceFeedforwardController, ResistanceFeedforwardConfig),
    "oracle": (OracleController, OracleConfig),
}
CONFIG_DIR = Path(__file__).resolve().parent.parent / "configs" / "baselines"


def tuned_config_path(name: str) -> Path:
    """``configs/baselines/<name>.yaml`` (may not exist)."""
    return CONFIG_DIR / f"{name}.yaml"


class PlantVersionWarning(UserWarning):
    """A controller config was tuned for another nominal plant than the latest (or for an
    unknown one): its gains and feedforward may not fit the ``-v1`` envs."""


def check_plant_version(name: str, data: dict[str, Any]) -> None:
    """Warn if config ``data`` (read from YAML; ``name`` says which) was not tuned for
    :data:`~pneumo_env.params.LATEST_PLANT_VERSION`.

    Warns:
        PlantVersionWarning: ``data["plant_version"]`` is another version, or is missing.
    """
    version = data.get("plant_version")
    if version == LATEST_PLANT_VERSION:
        return
    if version is None:
        msg = f"{name} has no plant_version: the plant it was tuned for is unknown"
    else:
        msg = f"{name} was tuned for plant {version!r}"
    warnings.warn(
        f"{msg}, not the latest nominal plant {LATEST_PLANT_VERSION!r} (the -"
        f"{LATEST_PLANT_VERSION} envs); retune it with scripts/tune_baselines.py",
        PlantVersionWarning,
        stacklevel=3,
    )


def make_config(name: str, config: Any = None) -> Any:
    """The config dataclass of controller ``name`` (see :func:`make_policy`)."""
    if name not in CONTROLLERS:
        raise ValueError(f"unknown controller {name!r}; valid: {sorted(CONTROLLERS)}")
    _, config_cls = CONTROLLERS[name]
    if isinstance(config, config_cls):
        return config
    source = None
    if config is None:
        path = tuned_config_path(name)
        config, source = (load_yaml(path), str(path)) if path.exists() else ({}, None)
    elif isinstance(config, (str, Path)):
        config, source = load_yaml(config), str(config)
    if not isinstance(config, dict):
        raise ValueError(f"config={config!r} must be a {config_cls.__name__}, mapping or path")
    config = dict(config)
    if source is not None or "plant_version" in config:  # a mapping: only if it says
        check_plant_version(source or f"{name} config mapping", config)
    config.pop("controller", None)
    config.pop("tuning", None)
    config.pop("plant_version", None)
    return config_from_dict(config_cls, config)


def make_policy(name: str, config: Any = None) -> ClassicController:
    """A controller by name; ``config`` as in :func:`make_config`."""
    resolved = make_config(name, config)  # raises on an unknown name
    return CONTROLLERS[name][0](resolved)


__all__ = [
    "CONTROLLERS",
    "ClassicController",
    "FuzzyConfig",
    "FuzzyIController",
    "GainScheduledConfig",
    "GainScheduledController",
    "OracleConfig",
    "OracleController",
    "PFeedforwardConfig",
    "PFeedforwardController",
    "PIDConfig",
    "PIDController",
    "PlantVersionWarning",
    "ResistanceFeedforwardConfig",
    "ResistanceFeedforwardController",
    "check_plant_version",
    "make_config",
    "make_policy",
]
