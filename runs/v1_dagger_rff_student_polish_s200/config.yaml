name: v1_dagger_rff_student_polish_s200
algo: ppo
env_id: PneumoActuatorRandomized-v1
env_kwargs:
  reference:
    type: family_mixture
  randomization:
    mixture:
    - plant_set: default
      weight: 0.5
    - plant_set: harsh
      weight: 0.5
  episode_steps: 1500
  max_episode_steps: 1500
  history: 16
  reference_history: 2
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 0.25
n_envs: 8
vec_env: dummy
asymmetric_critic: false
total_timesteps: 750000
seed: 200
normalize_obs: false
eval_env_id: PneumoActuatorRandomized-v1
eval_env_kwargs:
  reference:
    type: family_mixture
  randomization:
    mixture:
    - plant_set: default
      weight: 0.5
    - plant_set: harsh
      weight: 0.5
  episode_steps: 1500
  max_episode_steps: 1500
  history: 16
  reference_history: 2
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 0.25
eval_seeds:
- 20000
- 20001
- 20002
- 20003
- 20004
eval_every: 100000
checkpoint_every: 500000
algo_kwargs:
  learning_rate: 2.0e-05
  n_steps: 512
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  target_kl: 0.02
policy_kwargs:
  net_arch:
  - 256
  - 256
  log_std_init: -1.5
out_dir: runs
progress_bar: false
init_from: runs/v1_dagger_h16_l1_feat300_ramp_big_rff_it12/model.zip
init_log_std: -3.2
env_groups:
- n_envs: 4
  env_kwargs:
    reference:
      type: family_mixture
      names:
      - driving_thesis
      - driving_smooth
      - step_ladder
      - end_stop_holds
  anchor_weight: 128.0
- n_envs: 4
  env_kwargs:
    reference:
      type: family_mixture
      names:
      - slow_ramps
      - sine
      - chirp
      - random_walk
    opening_weight: 4.0
init_widen: false
anchor_weight: 32.0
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
_provenance:
  plant_version: v1
  package_version: 0.2.0
  git_revision: 0b92376c070f780a7ac2a9e8cebb1a62c79c93fb
  train_wall_s: 363.7
  num_timesteps: 753664
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  numpy: 2.4.6
