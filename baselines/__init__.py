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
(None) its tuned config. The tuned configs are package data, ``baselines/configs/<name>.yaml``,
read with :mod:`importlib.resources`: a wheel and a checkout give the same controller. The
registry says which controllers have a tuned file; if one that should is missing, that is
an error, never a silent fall-back to the untuned defaults. ``oracle`` has no tuned file by
design (see :data:`CONTROLLERS`).
"""

from __future__ import annotations

import warnings
from importlib import resources
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import Any, NamedTuple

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

TUNED_DIR = "configs"
"""Folder of the tuned configs inside the ``baselines`` package (package data)."""


class Controller(NamedTuple):
    """One registry entry: the policy class, its config dataclass and its tuned file."""

    policy: type
    config: type
    tuned: str | None
    """File name in ``baselines/configs/`` of its tuned config; None: it has none by design
    (its defaults are the controller)."""


CONTROLLERS: dict[str, Controller] = {
    "pid": Controller(PIDController, PIDConfig, "pid.yaml"),
    "fuzzy_i": Controller(FuzzyIController, FuzzyConfig, "fuzzy_i.yaml"),
    "p_feedforward": Controller(PFeedforwardController, PFeedforwardConfig, "p_feedforward.yaml"),
    "gain_scheduled": Controller(
        GainScheduledController, GainScheduledConfig, "gain_scheduled.yaml"
    ),
    "resistance_feedforward": Controller(
        ResistanceFeedforwardController,
        ResistanceFeedforwardConfig,
        "resistance_feedforward.yaml",
    ),
    # The oracle is not tuned: its lookahead on the true plant is defined by its defaults.
    "oracle": Controller(OracleController, OracleConfig, None),
}


def tuned_dir() -> Traversable:
    """``baselines/configs/``, the tuned configs (and the identification record
    ``feedforward_nominal.yaml``), wherever the package is installed."""
    return resources.files("baselines").joinpath(TUNED_DIR)


def tuned_config_file(name: str) -> Traversable | None:
    """The tuned config file of controller ``name``; None if it has none by design.

    Raises:
        ValueError: unknown controller.
    """
    if name not in CONTROLLERS:
        raise ValueError(f"unknown controller {name!r}; valid: {sorted(CONTROLLERS)}")
    tuned = CONTROLLERS[name].tuned
    return None if tuned is None else tuned_dir().joinpath(tuned)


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
    """The config dataclass of controller ``name`` (see :func:`make_policy`).

    Raises:
        ValueError: unknown controller, unknown field or out-of-range value.
        FileNotFoundError: ``config`` is None and the controller's tuned file is missing.
    """
    file = tuned_config_file(name)  # raises on an unknown name
    config_cls = CONTROLLERS[name].config
    if isinstance(config, config_cls):
        return config
    source = None
    if config is None:
        if file is None:
            config = {}
        elif not file.is_file():
            raise FileNotFoundError(
                f"tuned config of {name!r} not found: {file} (package data of baselines; "
                "the installation is incomplete)"
            )
        else:
            config, source = load_yaml(file), str(file)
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
    return CONTROLLERS[name].policy(resolved)


__all__ = [
    "CONTROLLERS",
    "ClassicController",
    "Controller",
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
    "ResistanceFeedforwardConfig",
    "ResistanceFeedforwardController",
    "make_config",
    "make_policy",
    "tuned_config_file",
    "tuned_dir",
]
