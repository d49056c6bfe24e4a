name: v1_dagger_h16_l1_feat300_ramp_big_rff_it12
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
residual:
  base: resistance_feedforward
  scale: 2.0
  base_config:
    supply_feedforward:
    - 0.21277
    - 0.1185
    - 0.00403
    exhaust_feedforward:
    - 0.34593
    - -0.10669
    - 0.00403
    feedforward_scale: 0.9188619957608251
    gain_supply: 4.587837953504416
    gain_exhaust: 9.677589767448668
    deadband: 0.0049356228955992
    gain_slope_supply: 1.0
    gain_slope_exhaust: 0.0
    resistance_slope_supply: 0.32682
    resistance_slope_exhaust: 0.38848
  error_gain: 0.0
seed: 40000
policy_kwargs:
  net_arch:
  - 256
  - 256
  log_std_init: -1.5
imitation:
  name: v1_dagger_h16_l1_feat300_ramp_big_rff_it12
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
  iterations: 12
  steps_per_iteration: 3000
  beta_decay: 0.5
  epochs: 15
  batch_size: 512
  learning_rate: 0.001
  loss: l1
  zero_weight: 1.0
  aux_parameter_weight: 0.0
  residual:
    base: resistance_feedforward
    scale: 2.0
    base_config:
      supply_feedforward:
      - 0.21277
      - 0.1185
      - 0.00403
      exhaust_feedforward:
      - 0.34593
      - -0.10669
      - 0.00403
      feedforward_scale: 0.9188619957608251
      gain_supply: 4.587837953504416
      gain_exhaust: 9.677589767448668
      deadband: 0.0049356228955992
      gain_slope_supply: 1.0
      gain_slope_exhaust: 0.0
      resistance_slope_supply: 0.32682
      resistance_slope_exhaust: 0.38848
    error_gain: 0.0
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
  git_revision: 6c21919e3361bec5a277aa93eb933e3ff7e499ae
  train_wall_s: 1992.4
  samples: 576000
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  numpy: 2.4.6
