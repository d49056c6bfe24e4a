"""Gymnasium IDs of pneumo-env (string entry points: nothing heavy is imported here).

======================================  =========================  ============  ===========
ID                                      reference                  randomised    steps
======================================  =========================  ============  ===========
``PneumoActuator-v1``                   random steps 0.5-3 s       no            500 (10 s)
``PneumoActuatorRandomized-v1``         random steps 0.5-3 s       ``default``   500 (10 s)
``PneumoDrivingCase-v1``                synthetic driving case     no            90,000 (1800 s)
``PneumoDrivingCaseRandomized-v1``      synthetic driving case     ``default``   90,000 (1800 s)
======================================  =========================  ============  ===========

Each ID also exists as ``-v0``: the same env on the v0 nominal plant (``params="v0"``), kept
bit for bit. The version is the plant's (:data:`pneumo_env.params.PLANT_VERSIONS`).

``gymnasium.make(ID, **kwargs)`` forwards keyword arguments to
:class:`~pneumo_env.envs.PneumoActuatorEnv` (unknown ones raise ``TypeError``);
``gymnasium.make_vec(ID, num_envs=N)`` builds the batched
:class:`~pneumo_env.envs.vector.PneumoActuatorVectorEnv`.
"""

from __future__ import annotations

from gymnasium.envs.registration import register, registry

ENTRY_POINT = "pneumo_env.envs.actuator:PneumoActuatorEnv"
VECTOR_ENTRY_POINT = "pneumo_env.envs.vector:PneumoActuatorVectorEnv"
TRAINING_STEPS = 500
DRIVING_CASE_STEPS = 90_000

PLANT_VERSION_OF_ID = {"v0": "v0", "v1": "v1"}
"""The nominal plant each ID version runs (:func:`pneumo_env.params.plant_params`)."""

_FAMILIES = {
    "PneumoActuator": (TRAINING_STEPS, {"reference": "random_steps"}),
    "PneumoActuatorRandomized": (
        TRAINING_STEPS,
        {"reference": "random_steps", "randomization": "default"},
    ),
    "PneumoDrivingCase": (
        DRIVING_CASE_STEPS,
        {"reference": "driving_case", "initial_position": (0.0, 0.0)},
    ),
    "PneumoDrivingCaseRandomized": (
        DRIVING_CASE_STEPS,
        {"reference": "driving_case", "initial_position": (0.0, 0.0), "randomization": "default"},
    ),
}

ENV_IDS = tuple(f"{name}-{v}" for v in PLANT_VERSION_OF_ID for name in _FAMILIES)
"""Every registered ID, v0 first."""
LATEST_ENV_IDS = tuple(i for i in ENV_IDS if i.endswith("-v1"))
"""The IDs of the latest version (what new experiments should use)."""

for _version, _plant in PLANT_VERSION_OF_ID.items():
    for _name, (_steps, _kwargs) in _FAMILIES.items():
        _env_id = f"{_name}-{_version}"
        if _env_id not in registry:
            register(
                id=_env_id,
                entry_point=ENTRY_POINT,
                vector_entry_point=VECTOR_ENTRY_POINT,
                max_episode_steps=_steps,
                kwargs={"episode_steps": _steps, "params": _plant, **_kwargs},
            )
