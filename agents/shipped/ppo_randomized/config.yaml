# Frozen by scripts/ship_agents.py from runs/ppo_randomized:
# the resolved training config, with the residual base controller's full config.
# Do not edit (manifest.json pins it).
name: ppo_randomized
algo: ppo
env_id: PneumoActuatorRandomized-v0
env_kwargs:
  history: 4
  include_coil_resistance: true
n_envs: 4
total_timesteps: 3000000
seed: 0
normalize_obs: false
eval_env_id: PneumoActuatorRandomized-v0
eval_env_kwargs:
  history: 4
  include_coil_resistance: true
eval_seeds:
- 10000
- 10001
- 10002
- 10003
- 10004
eval_every: 100000
checkpoint_every: 500000
algo_kwargs:
  learning_rate: 0.0003
  n_steps: 512
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
policy_kwargs:
  net_arch:
  - 64
  - 64
out_dir: runs
progress_bar: false
_provenance:
  train_wall_s: 2674.9
  num_timesteps: 3000320
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  numpy: 2.4.6
