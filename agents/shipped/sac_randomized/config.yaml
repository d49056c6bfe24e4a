# Frozen by scripts/ship_agents.py from runs/sac_randomized:
# the resolved training config, with the residual base controller's full config.
# Do not edit (manifest.json pins it).
name: sac_randomized
algo: sac
env_id: PneumoActuatorRandomized-v0
env_kwargs:
  history: 4
  include_coil_resistance: true
n_envs: 1
total_timesteps: 60000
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
eval_every: 10000
checkpoint_every: 30000
algo_kwargs:
  learning_rate: 0.0003
  buffer_size: 100000
  learning_starts: 2000
  batch_size: 256
  tau: 0.005
  gamma: 0.98
  train_freq: 1
  gradient_steps: 1
  ent_coef: auto
policy_kwargs:
  net_arch:
  - 64
  - 64
  use_sde: false
out_dir: runs
progress_bar: false
_provenance:
  train_wall_s: 1225.5
  num_timesteps: 60000
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  numpy: 2.4.6
