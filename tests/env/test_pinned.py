"""Same seed, same numbers: the ``-v0`` IDs reproduce trajectories pinned before the engine.

``tests/env/data/pinned_v0.npz`` was recorded by ``scripts/pin_trajectories.py`` at commit
93bdc52, when the single and the vector env still had their own step code; the episode
engine must reproduce every observation, reward, pressure and opening count bit for bit.
"""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
PINNED = np.load(Path(__file__).parent / "data" / "pinned_v0.npz")


def _recorder():
    spec = importlib.util.spec_from_file_location("pin", ROOT / "scripts" / "pin_trajectories.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


REC = _recorder()


@pytest.mark.filterwarnings("ignore::DeprecationWarning")
@pytest.mark.parametrize("name", sorted(REC.CASES))
def test_single_env_reproduces_pinned_trajectory(name: str) -> None:
    got = REC.run_single(*REC.CASES[name])
    for key, value in got.items():
        np.testing.assert_array_equal(value, PINNED[f"{name}/{key}"], err_msg=f"{name}/{key}")


@pytest.mark.filterwarnings("ignore::DeprecationWarning")
def test_vector_env_reproduces_pinned_trajectory_across_autoreset() -> None:
    got = REC.run_vector(*REC.VECTOR_CASE)
    assert got["truncated"].any()  # the pinned stretch crosses an autoreset
    for key, value in got.items():
        np.testing.assert_array_equal(value, PINNED[f"vector/{key}"], err_msg=f"vector/{key}")
