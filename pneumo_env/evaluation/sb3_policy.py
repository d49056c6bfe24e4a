"""A saved stable-baselines3 model as a policy of the evaluation harness.

``stable_baselines3`` is imported only when such a policy is built, so ``import pneumo_env``
stays free of torch.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

POLICY_ENV_KWARGS = ("action_mode", "include_coil_resistance", "history", "privileged")
"""Env options a trained policy needs (what it observes and how it acts). The rest of its
training env (reference, episode length, randomisation, reward) belongs to the scenario."""


class SB3Policy:
    """``predict`` of a trained agent plus the env options it was trained with.

    Args:
        run_dir: a run folder of ``agents/train.py`` (``model.zip`` and ``config.yaml``), or
            a ``.zip`` model inside one (e.g. ``runs/x/best_model.zip``, the held-out best).
        name: label in tables (default: algorithm and run name, e.g. ``PPO (ppo_randomized)``,
            with the file's stem appended for a model other than ``model.zip``).
    """

    def __init__(self, run_dir: str | Path, name: str | None = None) -> None:
        from stable_baselines3 import PPO, SAC

        run_dir = Path(run_dir)
        if run_dir.suffix == ".zip":
            model_file, run_dir = run_dir, run_dir.parent
        else:
            model_file = run_dir / "model.zip"
        if not model_file.exists():
            raise FileNotFoundError(f"no trained model at {model_file}")
        cfg = yaml.safe_load((run_dir / "config.yaml").read_text())
        algos = {"ppo": PPO, "sac": SAC}
        if cfg.get("algo") not in algos:
            raise ValueError(
                f"{run_dir}/config.yaml: algo={cfg.get('algo')!r} not in {list(algos)}"
            )
        self.model = algos[cfg["algo"]].load(model_file, device="cpu")
        label = cfg.get("name", run_dir.name)
        if model_file.name != "model.zip":
            label += f", {model_file.stem}"
        self.name = name or f"{cfg['algo'].upper()} ({label})"
        trained = cfg.get("eval_env_kwargs") or {}
        self.env_kwargs: dict[str, Any] = {
            k: v for k, v in trained.items() if k in POLICY_ENV_KWARGS
        }
        self.run_dir = run_dir
        self._residual = None
        if cfg.get("residual") is not None:  # agent + base controller (agents/residual.py)
            from agents.residual import ResidualConfig, ResidualPolicy

            rc = ResidualConfig.from_dict(cfg["residual"])
            self._residual = ResidualPolicy(self.model, rc, self.env_kwargs)
            self.name = name or f"{self.name} on {rc.base}"

    def describe(self) -> dict[str, Any]:
        """Name, run folder and training config as plain data (written beside results)."""
        cfg = yaml.safe_load((self.run_dir / "config.yaml").read_text())
        return {"agent": self.name, "run_dir": str(self.run_dir), "config": cfg}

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
