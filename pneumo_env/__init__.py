"""pneumo-env: RL environment for a PWM-driven electro-pneumatic actuator."""

from pneumo_env import _numba_cache

_numba_cache.install()  # before any kernel is decorated: a cache problem never stops import

from pneumo_env import registration  # noqa: E402
from pneumo_env.registration import ENV_IDS, LATEST_ENV_IDS  # noqa: E402

__all__ = ["ENV_IDS", "LATEST_ENV_IDS", "registration"]
