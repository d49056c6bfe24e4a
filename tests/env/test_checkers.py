"""Gymnasium's and SB3's env checkers, imports, registration."""

from __future__ import annotations

import subprocess
import sys
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from pneumo_env.envs import PneumoActuatorEnv
from pneumo_env.registration import ENV_IDS


def test_gymnasium_check_env_with_render(env_id: str, strict_warnings: None) -> None:
    env = gym.make(env_id, render_mode="rgb_array")
    check_env(env.unwrapped)
    env.close()


def test_gymnasium_check_env_options(strict_warnings: None) -> None:
    env = PneumoActuatorEnv(
        history=3,
        privileged=True,
        include_coil_resistance=True,
        sensor_noise_std=0.01,
        quantization_step=0.001,
        randomization="training",
    )
    check_env(env, skip_render_check=True)


OPTION_SETS = [
    {},
    {"history": 3, "include_coil_resistance": True, "privileged": True},
    {"reference_history": 4, "history": 1},
    {"include_supply_pressure": True, "randomization": "default"},
    {"identification_window": 50, "history": 2},
    {"sensor_noise_std": 0.01, "quantization_step": 0.001, "squared_error": True},
    {"action_mode": "two_channel", "history": 2},
]


@pytest.mark.parametrize("options", OPTION_SETS, ids=lambda o: ",".join(o) or "defaults")
@pytest.mark.parametrize("any_id", ENV_IDS)
def test_both_checkers_on_every_id_and_option(any_id: str, options: dict) -> None:
    """Gymnasium's and SB3's checkers with every warning an error, on every registered ID
    (v0 and v1) and option set. The two-channel action space is ``Box(0, 1, (2,))`` on
    purpose: its entries are the two valves' duties, physical fractions of the PWM period,
    as in thesis (2.1). SB3's checker warns about any non-symmetric box; the recommended way
    to train on it is ``gymnasium.wrappers.RescaleAction(env, -1, 1)``, which is what this
    test checks (the unwrapped env passes Gymnasium's checker as it is)."""
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # "-v0 is out of date"
        env = gym.make(any_id, **options)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped, skip_render_check=True)
        if options.get("action_mode") == "two_channel":
            ones = np.ones(2, np.float32)
            env = gym.wrappers.RescaleAction(env, -ones, ones)
        sb3_check_env(env, warn=True)
    env.close()


def test_unknown_kwarg_raises(env_id: str) -> None:
    with pytest.raises(TypeError, match="not_an_option"):
        gym.make(env_id, not_an_option=1)


def test_make_forwards_kwargs() -> None:
    env = gym.make("PneumoActuator-v1", history=2, action_mode="two_channel")
    assert env.action_space.shape == (2,)
    assert env.observation_space.shape == (3 + 2 + 2 + 2 * 2,)


def test_params_from_yaml(tmp_path) -> None:
    from pneumo_env.params import PlantParams

    path = tmp_path / "plant.yaml"
    PlantParams().replace(supply_pressure_pa=7.5e5).to_yaml(path)
    env = gym.make("PneumoActuator-v1", params=str(path))
    _, info = env.reset(seed=0)
    assert info["episode_params"]["supply_pressure_pa"] == 7.5e5


def test_make_vec_uses_native_vector_env() -> None:
    from pneumo_env.envs.vector import PneumoActuatorVectorEnv

    envs = gym.make_vec("PneumoDrivingCase-v1", num_envs=2)
    assert isinstance(envs.unwrapped, PneumoActuatorVectorEnv)
    assert envs.unwrapped.max_episode_steps == 90_000


_NO_TORCH = """
import sys
import gymnasium as gym
import pneumo_env
env = gym.make("PneumoActuatorRandomized-v1")
env.reset(seed=0)
env.step(env.action_space.sample())
vec = gym.make_vec("PneumoActuator-v1", num_envs=2)
vec.reset(seed=0)
bad = [m for m in ("torch", "stable_baselines3", "matplotlib") if m in sys.modules]
assert not bad, bad
"""


def test_import_does_not_pull_torch() -> None:
    subprocess.run([sys.executable, "-c", _NO_TORCH], check=True)


_HUMAN = """
import matplotlib
matplotlib.use("Agg")
import numpy as np
from pneumo_env.envs import PneumoActuatorEnv
env = PneumoActuatorEnv(render_mode="human")
env.reset(seed=0)
for _ in range(30):
    env.step(np.array([0.4], np.float32))
env.render()
env.close()
"""


def test_human_render_runs_headless() -> None:
    subprocess.run([sys.executable, "-W", "ignore", "-c", _HUMAN], check=True)


_FOOTPRINT = """
import resource
import sys
import gymnasium as gym
import numpy as np
import pneumo_env
env = gym.make("PneumoActuator-v1")
env.reset(seed=0)
rng = np.random.default_rng(0)
for _ in range(2000):
    _, _, terminated, truncated, _ = env.step(rng.uniform(-1, 1, 1).astype(np.float32))
    if terminated or truncated:
        env.reset()
bad = [m for m in ("torch", "stable_baselines3", "matplotlib") if m in sys.modules]
assert not bad, bad
# ru_maxrss of a child started by a big parent (pytest) carries the parent's RSS at fork
# across exec; VmHWM is this process image's own peak. From a shell, both agree.
status = open("/proc/self/status").read()
peak_kib = int(status.split("VmHWM:")[1].split()[0])
peak_mb = peak_kib / 1024
assert peak_mb < 250, f"peak RSS {peak_mb:.0f} MB"
maxrss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(f"peak RSS {peak_mb:.0f} MB (ru_maxrss {maxrss_mb:.0f} MB)")
"""


@pytest.mark.skipif(sys.platform != "linux", reason="reads /proc/self/status")
def test_one_env_for_2000_steps_stays_under_250_mb() -> None:
    subprocess.run([sys.executable, "-c", _FOOTPRINT], check=True)
