"""A saved stable-baselines3 model as a policy of the evaluation harness.

``stable_baselines3`` is imported only when such a policy is built, so ``import pneumo_env``
stays free of torch.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml


class SB3Policy:
    """``predict`` of a trained agent plus the env options it was trained with.

    Args:
        run_dir: a run folder of ``agents/train.py`` (``model.zip`` and ``config.yaml``).
        name: label in tables (default: the algorithm, e.g. ``PPO``).
    """

    def __init__(self, run_dir: str | Path, name: str | None = None) -> None:
        from stable_baselines3 import PPO, SAC

        run_dir = Path(run_dir)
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
        self.name = name or cfg["algo"].upper()
        self.env_kwargs: dict[str, Any] = dict(cfg.get("eval_env_kwargs") or {})
        self.run_dir = run_dir

    def describe(self) -> dict[str, Any]:
        """Name, run folder and training config as plain data (written beside results)."""
        cfg = yaml.safe_load((self.run_dir / "config.yaml").read_text())
        return {"agent": self.name, "run_dir": str(self.run_dir), "config": cfg}

    def reset(self) -> None:
        """Stateless (MLP policy)."""

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        return self.model.predict(obs, state, episode_start, deterministic)
