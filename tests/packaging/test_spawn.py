"""The IDs in processes that never imported pneumo_env (``spawn`` / ``forkserver`` workers).

Gymnasium 1.x has no plugin mechanism: since 1.0.0 it no longer loads ``gymnasium.envs``
entry points (``load_plugin_envs`` was removed), so no installed metadata can put an ID into
a fresh process's registry. A plain ID therefore exists only where ``pneumo_env`` was
imported. What works in every process, as gymnasium documents for external envs:

* the module-qualified ID ``"pneumo_env:PneumoActuator-v0"``: ``gymnasium.make`` imports
  ``pneumo_env`` in whichever process makes the env;
* ``gymnasium.make_vec(ID, vectorization_mode="async")``: it resolves the ID in the parent
  and hands the workers the spec, whose string entry point imports the env class.

Each check runs a user-style script (guarded ``__main__``, ``import pneumo_env`` only in the
parent) in a fresh interpreter.
"""

from __future__ import annotations

import json
import subprocess
import sys

import gymnasium
import pytest

SCRIPT = r"""
import functools, json, multiprocessing as mp, sys
import gymnasium as gym

def child(queue, env_id):
    imported = "pneumo_env" in sys.modules
    try:
        obs, _ = gym.make(env_id).reset(seed=3)
        queue.put({"imported_before_make": imported, "result": "ok", "obs": obs.tolist()})
    except Exception as err:
        queue.put({"imported_before_make": imported, "result": type(err).__name__})

def in_child(env_id, method):
    ctx = mp.get_context(method)
    queue = ctx.Queue()
    proc = ctx.Process(target=child, args=(queue, env_id))
    proc.start()
    out = queue.get(timeout=240)
    proc.join(60)
    return out

def async_vector(env_id, method):
    envs = gym.vector.AsyncVectorEnv([functools.partial(gym.make, env_id)] * 2, context=method)
    obs, _ = envs.reset(seed=[3, 4])
    envs.close()
    return obs.tolist()

def make_vec(env_id, method):
    envs = gym.make_vec(env_id, num_envs=2, vectorization_mode="async",
                        vector_kwargs={"context": method})
    obs, _ = envs.reset(seed=[3, 4])
    envs.close()
    return obs.tolist()

def sb3_subproc(env_id, method):
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv
    envs = make_vec_env(env_id, n_envs=2, seed=3, vec_env_cls=SubprocVecEnv,
                        vec_env_kwargs={"start_method": method})
    obs = envs.reset()
    envs.close()
    return obs.tolist()

if __name__ == "__main__":
    import pneumo_env  # noqa: F401  (the parent registers the IDs; the children do not)
    check, env_id, method = sys.argv[1:4]
    print(json.dumps(globals()[check](env_id, method)))
"""


def _run(tmp_path, check: str, env_id: str, method: str):
    script = tmp_path / "user_script.py"
    script.write_text(SCRIPT)
    out = subprocess.run(
        [sys.executable, str(script), check, env_id, method],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=600,
        check=True,
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def _reset(env_id: str, seed: int) -> list[float]:
    import pneumo_env  # noqa: F401

    return gymnasium.make(env_id).reset(seed=seed)[0].tolist()


def test_gymnasium_has_no_plugin_loader():
    """Why there is no ``gymnasium.envs`` entry point: nothing would read it."""
    from gymnasium.envs import registration

    assert not hasattr(registration, "load_plugin_envs")
    assert not hasattr(registration, "load_env_plugins")


@pytest.mark.parametrize("method", ["spawn", "forkserver"])
def test_a_plain_id_is_unknown_in_a_child_that_did_not_import_pneumo_env(tmp_path, method):
    out = _run(tmp_path, "in_child", "PneumoActuator-v0", method)
    assert out == {"imported_before_make": False, "result": "NameNotFound"}


@pytest.mark.parametrize("method", ["spawn", "forkserver"])
def test_the_qualified_id_works_in_a_child_that_did_not_import_pneumo_env(tmp_path, method):
    out = _run(tmp_path, "in_child", "pneumo_env:PneumoActuator-v0", method)
    assert out["imported_before_make"] is False and out["result"] == "ok"
    assert out["obs"] == _reset("PneumoActuator-v0", 3)  # the same env as in-process


@pytest.mark.parametrize("method", ["spawn", "forkserver"])
def test_async_vector_env_with_the_qualified_id(tmp_path, method):
    obs = _run(tmp_path, "async_vector", "pneumo_env:PneumoActuator-v0", method)
    assert obs == [_reset("PneumoActuator-v0", 3), _reset("PneumoActuator-v0", 4)]


def test_make_vec_async_with_the_plain_id(tmp_path):
    obs = _run(tmp_path, "make_vec", "PneumoActuatorRandomized-v0", "spawn")
    assert obs == [_reset("PneumoActuatorRandomized-v0", s) for s in (3, 4)]


@pytest.mark.slow
def test_sb3_subproc_vec_env_with_the_qualified_id(tmp_path):
    pytest.importorskip("stable_baselines3")
    obs = _run(tmp_path, "sb3_subproc", "pneumo_env:PneumoActuatorRandomized-v0", "spawn")
    # make_vec_env seeds env k with seed + k
    assert obs == [_reset("PneumoActuatorRandomized-v0", s) for s in (3, 4)]
