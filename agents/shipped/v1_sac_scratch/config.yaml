# Frozen by scripts/ship_agents.py from runs/v1_sac_scratch:
# the resolved training config, with the residual base controller's full config.
# Do not edit (manifest.json pins it).
name: v1_sac_scratch
algo: sac
env_id: PneumoActuatorRandomized-v1
env_kwargs:
  reference:
    type: family_mixture
  episode_steps: 1500
  max_episode_steps: 1500
  history: 4
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2.0
n_envs: 1
vec_env: dummy
asymmetric_critic: false
total_timesteps: 60000
seed: 100
normalize_obs: false
eval_env_id: PneumoActuatorRandomized-v1
eval_env_kwargs:
  reference:
    type: family_mixture
  episode_steps: 1500
  max_episode_steps: 1500
  history: 4
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2.0
eval_seeds:
- 20000
- 20001
- 20002
- 20003
- 20004
eval_every: 10000
checkpoint_every: 0
algo_kwargs:
  learning_rate: 0.0003
  buffer_size: 200000
  learning_starts: 2000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
policy_kwargs:
  net_arch:
  - 64
  - 64
out_dir: runs
progress_bar: false
init_from: null
residual: null
_provenance:
  plant_version: v1
  package_version: 0.1.0
  git_revision: 6ed17dc6d44111d8c4ff9b8bd78b48eab3936488
  train_wall_s: 309.0
  num_timesteps: 60000
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  numpy: 2.4.6
