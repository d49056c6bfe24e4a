"""Every shipped training and imitation config (configs/agents/*.yaml) loads, validates and
builds its envs: a renamed field or option fails here, not half-way into a training run."""

from pathlib import Path

import pytest

from agents.imitate import ImitationConfig
from agents.imitate import check_env as check_imitation_env
from agents.train import TrainConfig, check_envs

CONFIGS = sorted((Path(__file__).resolve().parents[2] / "configs" / "agents").glob("*.yaml"))


def test_the_config_folder_is_found():
    assert len(CONFIGS) >= 20


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.stem)
def test_config_loads_and_builds_its_envs(path):
    """An imitation config (no ``algo``) is an ImitationConfig, every other one a TrainConfig;
    its name is its file name, so runs and configs match one to one."""
    import yaml

    data = yaml.safe_load(path.read_text())
    if "algo" in data:
        cfg = TrainConfig.from_yaml(path)
        check_envs(cfg)
        if cfg.init_from:
            assert cfg.init_from.endswith(".zip"), cfg.init_from
    else:
        cfg = ImitationConfig.from_yaml(path)
        check_imitation_env(cfg)
    assert cfg.name == path.stem
