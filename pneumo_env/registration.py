"""Gymnasium IDs of pneumo-env (string entry points: nothing heavy is imported here).

======================================  =========================  ============  ===========
ID                                      reference                  randomised    steps
======================================  =========================  ============  ===========
``PneumoActuator-v0``                   random steps 0.5-3 s       no            500 (10 s)
``PneumoActuatorRandomized-v0``         random steps 0.5-3 s       ``TRAINING``  500 (10 s)
``PneumoDrivingCase-v0``                synthetic driving case     no            90,000 (1800 s)
``PneumoDrivingCaseRandomized-v0``      synthetic driving case     ``TRAINING``  90,000 (1800 s)
======================================  =========================  ============  ===========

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

ENV_IDS = (
    "PneumoActuator-v0",
    "PneumoActuatorRandomized-v0",
    "PneumoDrivingCase-v0",
    "PneumoDrivingCaseRandomized-v0",
)

_SPECS = {
    "PneumoActuator-v0": (TRAINING_STEPS, {"reference": "random_steps"}),
    "PneumoActuatorRandomized-v0": (
        TRAINING_STEPS,
        {"reference": "random_steps", "randomization": "training"},
    ),
    "PneumoDrivingCase-v0": (
        DRIVING_CASE_STEPS,
        {"reference": "driving_case", "initial_position": (0.0, 0.0)},
    ),
    "PneumoDrivingCaseRandomized-v0": (
        DRIVING_CASE_STEPS,
        {"reference": "driving_case", "initial_position": (0.0, 0.0), "randomization": "training"},
    ),
}

for _env_id, (_steps, _kwargs) in _SPECS.items():
    if _env_id not in registry:
        register(
            id=_env_id,
            entry_point=ENTRY_POINT,
            vector_entry_point=VECTOR_ENTRY_POINT,
            max_episode_steps=_steps,
            kwargs={"episode_steps": _steps, **_kwargs},
        )
