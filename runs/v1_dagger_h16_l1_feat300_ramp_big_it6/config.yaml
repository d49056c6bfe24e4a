name: v1_dagger_h16_l1_feat300_ramp_big_it6
algo: ppo
env_id: PneumoActuatorRandomized-v1
env_kwargs: &id001
  reference:
    type: family_mixture
  episode_steps: 1500
  max_episode_steps: 1500
  history: 16
  reference_history: 2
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
  - 256
  - 256
  log_std_init: -1.5
imitation:
  name: v1_dagger_h16_l1_feat300_ramp_big_it6
  env_id: PneumoActuatorRandomized-v1
  env_kwargs:
    reference:
      type: family_mixture
    episode_steps: 1500
    max_episode_steps: 1500
    history: 16
    reference_history: 2
    include_coil_resistance: true
    error_weight: 100.0
    opening_weight: 2.0
  n_envs: 16
  seed: 40000
  oracle:
    fine_band:
    - 0.15
    - 0.4
    - 0.01
    opening_weight: 0.01
    horizon: 3
    reference_model: ramp
  iterations: 6
  steps_per_iteration: 3000
  beta_decay: 0.5
  epochs: 15
  batch_size: 512
  learning_rate: 0.001
  loss: l1
  zero_weight: 1.0
  aux_parameter_weight: 0.0
  residual: null
  value_warmup_steps: 2000
  gamma: 0.98
  policy_kwargs:
    net_arch:
    - 256
    - 256
    log_std_init: -1.5
  features:
    error_gain: 300.0
    velocity_gain: 300.0
  out_dir: runs
  progress: true
_provenance:
  plant_version: v1
  package_version: 0.2.0
  git_revision: 77dce6ad47da56c67a7fb062ab42888c872f67a6
  train_wall_s: 818.0
  samples: 288000
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  numpy: 2.4.6
