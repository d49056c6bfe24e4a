name: v1_bc
algo: ppo
env_id: PneumoActuatorRandomized-v1
env_kwargs: &id001
  reference:
    type: family_mixture
  episode_steps: 1500
  max_episode_steps: 1500
  history: 4
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2.0
eval_env_id: PneumoActuatorRandomized-v1
eval_env_kwargs: *id001
normalize_obs: false
residual: null
seed: 40000
policy_kwargs:
  net_arch:
  - 128
  - 128
  log_std_init: -1.5
imitation:
  name: v1_bc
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
  n_envs: 16
  seed: 40000
  oracle: {}
  iterations: 1
  steps_per_iteration: 18000
  beta_decay: 0.5
  epochs: 30
  batch_size: 512
  learning_rate: 0.001
  value_warmup_steps: 0
  gamma: 0.98
  policy_kwargs:
    net_arch:
    - 128
    - 128
    log_std_init: -1.5
  out_dir: runs
  progress: true
_provenance:
  plant_version: v1
  package_version: 0.1.0
  git_revision: accaef66ff7e6c237457e80e812557771bcc1ba4
  train_wall_s: 436.2
  samples: 288000
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  numpy: 2.4.6
