"""pneumo-env: RL environment for a PWM-driven electro-pneumatic actuator."""

from pneumo_env import registration
from pneumo_env.registration import ENV_IDS, LATEST_ENV_IDS

__all__ = ["ENV_IDS", "LATEST_ENV_IDS", "registration"]
