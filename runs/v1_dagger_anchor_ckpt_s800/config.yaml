name: v1_dagger_anchor_ckpt_s800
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
vec_env: native
asymmetric_critic: false
total_timesteps: 1500000
seed: 800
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
checkpoint_every: 150000
algo_kwargs:
  learning_rate: 0.0001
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
init_from: runs/v1_dagger_h16_l1_feat300_ramp_big/model.zip
init_log_std: -2.5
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
- n_envs: 4
  env_kwargs:
    reference:
      type: family_mixture
      names:
      - slow_ramps
      - sine
      - chirp
      - random_walk
    opening_weight: 2.0
init_widen: false
anchor_weight: 4.0
residual: null
_provenance:
  plant_version: v1
  package_version: 0.2.0
  git_revision: f2831f7ca384e7d4e55d2acacb0c0b881f303b9e
  train_wall_s: 1048.7
  num_timesteps: 1503232
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  numpy: 2.4.6
