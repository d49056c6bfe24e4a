"""A short SB3 PPO run on a registered ID, end to end."""

from __future__ import annotations

import gymnasium as gym
import numpy as np


def test_ppo_runs_end_to_end() -> None:
    from stable_baselines3 import PPO
    from stable_baselines3.common.evaluation import evaluate_policy
    from stable_baselines3.common.monitor import Monitor

    env = gym.make("PneumoActuatorRandomized-v1")
    model = PPO(
        "MlpPolicy", env, n_steps=256, batch_size=64, n_epochs=2, seed=0, device="cpu", verbose=0
    )
    model.learn(total_timesteps=2048)
    obs, _ = env.reset(seed=1)
    action, _ = model.predict(obs, deterministic=True)
    assert env.action_space.contains(action)
    eval_env = Monitor(gym.make("PneumoActuator-v1", max_episode_steps=50))
    mean, _ = evaluate_policy(model, eval_env, n_eval_episodes=2)
    assert np.isfinite(mean)
