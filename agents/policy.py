"""A trained stable-baselines3 agent as a policy of the evaluation harness.

``load_agent("ppo_randomized")`` loads a shipped agent, ``load_agent("runs/x")`` a run
folder of :mod:`agents.train` (see :mod:`agents.catalog` for how agents are named). The
policy applies everything the agent was trained with:

* the env options it observes and acts through (:data:`POLICY_ENV_KWARGS`, merged into the
  evaluation env by the harness);
* its ``VecNormalize`` observation statistics (``vecnormalize.pkl``), in evaluation mode:
  observations are normalised, the statistics are never updated;
* for a residual agent (:mod:`agents.residual`), its base controller, built from the base
  config frozen in its ``config.yaml`` (the tuned file only for an old run folder that
  predates freezing).

A model whose algorithm differs from its config's ``algo``, a corrupt or missing file:
``ValueError`` or ``FileNotFoundError`` with one line naming the file.
``stable_baselines3`` is imported only when an agent is loaded.
"""

from __future__ import annotations

import io
import json
import pickle
import zipfile
from typing import Any

import numpy as np

from agents.catalog import AgentFiles, locate

POLICY_ENV_KWARGS = (
    "action_mode",
    "include_coil_resistance",
    "history",
    "privileged",
    "reference_history",
    "include_supply_pressure",
    "identification_window",
)
"""Env options a trained policy needs (what it observes and how it acts). The rest of its
training env (reference, episode length, randomisation, reward) belongs to the scenario."""

_ALGO_KEYS = {"ppo": "clip_range", "sac": "target_entropy"}
"""A key of the SB3 ``data`` record only that algorithm saves."""


def _sb3() -> Any:
    try:
        import stable_baselines3
    except ImportError:
        raise ImportError(
            "trained agents need stable-baselines3 and torch: pip install 'pneumo-env[rl]'"
        ) from None
    return stable_baselines3


def model_algo(data: bytes, where: str) -> str:
    """``"ppo"``, ``"sac"`` or ``"recurrent_ppo"``: the algorithm that saved the SB3 zip
    ``data``.

    Raises:
        ValueError: not an SB3 model zip, or another algorithm.
    """
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as zf:
            record = json.loads(zf.read("data"))
    except (zipfile.BadZipFile, KeyError, ValueError) as err:
        raise ValueError(f"{where}: not a stable-baselines3 model ({err})") from None
    found = [algo for algo, key in _ALGO_KEYS.items() if key in record]
    module = str((record.get("policy_class") or {}).get("__module__", ""))
    if found == ["ppo"] and module.startswith("sb3_contrib.common.recurrent"):
        found = ["recurrent_ppo"]
    if len(found) != 1:
        raise ValueError(f"{where}: a model of neither {list(_ALGO_KEYS)}")
    return found[0]


def load_vecnormalize(data: bytes, where: str, observation_space: Any) -> Any:
    """The pickled ``VecNormalize`` of a run, frozen for evaluation.

    Its ``training`` is switched off (statistics are never updated) and reward
    normalisation with it; only :meth:`normalize_obs` is used, so no env is attached.

    Raises:
        ValueError: not a VecNormalize pickle, or statistics of another observation shape.
    """
    from stable_baselines3.common.vec_env import VecNormalize

    try:
        vecnorm = pickle.loads(data)
    except Exception as err:  # a corrupt pickle raises any of several types
        raise ValueError(f"{where}: not a VecNormalize pickle ({err})") from None
    if not isinstance(vecnorm, VecNormalize):
        raise ValueError(f"{where}: holds a {type(vecnorm).__name__}, not a VecNormalize")
    vecnorm.training = False
    vecnorm.norm_reward = False
    shape = tuple(np.shape(vecnorm.obs_rms.mean)) if vecnorm.norm_obs else None
    if vecnorm.norm_obs and shape != tuple(observation_space.shape):
        raise ValueError(
            f"{where}: statistics of observation shape {shape}, the model observes "
            f"{tuple(observation_space.shape)}"
        )
    return vecnorm


class NormalizedModel:
    """An SB3 model behind its frozen ``VecNormalize``: ``predict`` normalises, then acts."""

    def __init__(self, model: Any, vecnormalize: Any) -> None:
        self.model = model
        self.vecnormalize = vecnormalize
        self.observation_space = model.observation_space
        self.action_space = model.action_space

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        x = self.vecnormalize.normalize_obs(np.asarray(obs, dtype=np.float32))
        return self.model.predict(x, state, episode_start, deterministic)


def load_model(files: AgentFiles) -> Any:
    """The SB3 model of ``files`` (behind its VecNormalize if it has one), on the CPU.

    Raises:
        ValueError: algorithm mismatch, corrupt model or statistics, statistics that the
            config does not expect (or missing ones that it does).
    """
    sb3 = _sb3()
    algo = files.config.get("algo")
    algos = {"ppo": sb3.PPO, "sac": sb3.SAC}
    if algo == "recurrent_ppo":
        from sb3_contrib import RecurrentPPO

        algos["recurrent_ppo"] = RecurrentPPO
    if algo not in algos:
        raise ValueError(f"{files.folder}/config.yaml: algo={algo!r} not in {list(algos)}")
    saved = model_algo(files.model, files.model_file)
    if saved != algo:
        raise ValueError(
            f"{files.model_file} holds a {saved.upper()} model but its config says algo={algo!r}"
        )
    model = algos[algo].load(io.BytesIO(files.model), device="cpu")
    normalize = bool(files.config.get("normalize_obs", False))
    where = f"{files.folder}/vecnormalize.pkl"
    if files.vecnormalize is None:
        if normalize:
            raise ValueError(f"{where} not found, but the config says normalize_obs: true")
        return model
    if not normalize:
        raise ValueError(f"{where} exists, but the config says normalize_obs: false")
    return NormalizedModel(
        model, load_vecnormalize(files.vecnormalize, where, model.observation_space)
    )


class SB3Policy:
    """``predict`` of a trained agent plus the env options it was trained with.

    Args:
        agent: a shipped agent's name or a run folder / ``.zip`` model inside one (see
            :mod:`agents.catalog`).
        name: label in tables (default: algorithm and run name, e.g. ``PPO (ppo_randomized)``,
            with the file's stem appended for a model other than ``model.zip``).
    """

    def __init__(self, agent: Any, name: str | None = None) -> None:
        files = locate(agent)
        cfg = files.config
        self.files = files
        self.model = load_model(files)
        self.name = name or f"{cfg['algo'].upper()} ({files.label})"
        trained = cfg.get("eval_env_kwargs") or {}
        self.env_kwargs: dict[str, Any] = {
            k: v for k, v in trained.items() if k in POLICY_ENV_KWARGS
        }
        self._residual = None
        if cfg.get("residual") is not None:  # agent + base controller (agents/residual.py)
            from agents.residual import ResidualConfig, ResidualPolicy

            rc = ResidualConfig.from_dict(cfg["residual"])
            self._residual = ResidualPolicy(self.model, rc, self.env_kwargs)
            self.name = name or f"{self.name} on {rc.base}"

    @property
    def run_dir(self) -> Any:
        """The agent's folder (a shipped agent's package-data folder or its run folder)."""
        return self.files.folder

    def describe(self) -> dict[str, Any]:
        """Name, source and training config as plain data (written beside results)."""
        out: dict[str, Any] = {"agent": self.name, "source": self.files.spec}
        if self.files.manifest is not None:
            out["shipped_version"] = self.files.manifest.get("version")
        else:
            out["run_dir"] = str(self.files.folder)
        if self._residual is not None:
            out["base_config"] = self._residual.base.describe()["config"]
        out["config"] = self.files.config
        return out

    def bind(self, env: Any) -> SB3Policy:
        """Check ``env`` is observed as in training (residual agents bind their base)."""
        if self._residual is not None:
            self._residual.bind(env)
        return self

    def reset(self) -> None:
        """Forget the base controller's memory (residual agents; an MLP alone is stateless)."""
        if self._residual is not None:
            self._residual.reset()

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        if self._residual is not None:
            return self._residual.predict(obs, state, episode_start, deterministic)
        return self.model.predict(obs, state, episode_start, deterministic)


def load_agent(agent: Any, name: str | None = None) -> SB3Policy:
    """:class:`SB3Policy` of a shipped agent (by name) or a run folder (by path)."""
    return SB3Policy(agent, name)
