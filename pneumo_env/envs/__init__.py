"""Gymnasium environments: the single env and its natively batched vector env."""

from pneumo_env.envs.actuator import PneumoActuatorEnv

__all__ = ["PneumoActuatorEnv", "PneumoActuatorVectorEnv"]


def __getattr__(name: str):  # the vector env is imported lazily
    if name == "PneumoActuatorVectorEnv":
        from pneumo_env.envs.vector import PneumoActuatorVectorEnv

        return PneumoActuatorVectorEnv
    raise AttributeError(name)
