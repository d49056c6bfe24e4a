name: v1_dagger_h8_ppo
algo: ppo
env_id: PneumoActuatorRandomized-v1
env_kwargs:
  reference:
    type: family_mixture
  episode_steps: 1500
  max_episode_steps: 1500
  history: 8
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2.0
n_envs: 8
vec_env: native
asymmetric_critic: false
total_timesteps: 1500000
seed: 100
normalize_obs: false
eval_env_id: PneumoActuatorRandomized-v1
eval_env_kwargs:
  reference:
    type: family_mixture
  episode_steps: 1500
  max_episode_steps: 1500
  history: 8
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2.0
eval_seeds:
- 20000
- 20001
- 20002
- 20003
- 20004
eval_every: 100000
checkpoint_every: 500000
algo_kwargs:
  learning_rate: 0.0001
  n_steps: 512
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
policy_kwargs:
  net_arch:
  - 128
  - 128
  log_std_init: -1.5
out_dir: runs
progress_bar: false
init_from: runs/v1_dagger_h8/model.zip
residual: null
_provenance:
  plant_version: v1
  package_version: 0.1.0
  git_revision: 46131c9502423c560aa4d4c3fd9da31c04470ae2
  train_wall_s: 381.1
  num_timesteps: 1503232
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  numpy: 2.4.6
