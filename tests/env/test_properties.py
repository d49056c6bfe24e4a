"""Property tests: any action sequence keeps the env finite and inside its spaces."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from pneumo_env.envs import PneumoActuatorEnv

_ENVS = {
    mode: PneumoActuatorEnv(
        action_mode=mode,
        history=2,
        privileged=True,
        include_coil_resistance=True,
        sensor_noise_std=0.02,
        quantization_step=0.002,
        randomization="training",
    )
    for mode in ("signed", "two_channel")
}


@settings(max_examples=25, deadline=None)
@given(
    mode=st.sampled_from(sorted(_ENVS)),
    seed=st.integers(0, 2**31 - 1),
    actions=arrays(np.float64, (30, 2), elements=st.floats(-1e6, 1e6, width=32)),
)
def test_any_actions_stay_in_spaces(mode: str, seed: int, actions: np.ndarray) -> None:
    env = _ENVS[mode]
    obs, _ = env.reset(seed=seed)
    n = env.action_space.shape[0]
    for a in actions:
        assert env.observation_space.contains(obs)
        obs, reward, terminated, truncated, info = env.step(a[:n].astype(np.float32))
        assert np.isfinite(reward) and reward <= 0.0
        assert all(np.isfinite(v) for v in info["state"].values())
        assert 0.0 <= info["duties"]["supply"] <= 1.0 and 0.0 <= info["duties"]["exhaust"] <= 1.0
        if mode == "signed":
            assert info["duties"]["supply"] == 0.0 or info["duties"]["exhaust"] == 0.0
