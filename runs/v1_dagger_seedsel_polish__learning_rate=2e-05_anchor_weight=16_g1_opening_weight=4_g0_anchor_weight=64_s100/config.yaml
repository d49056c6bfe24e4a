name: v1_dagger_seedsel_polish__learning_rate=2e-05_anchor_weight=16_g1_opening_weight=4_g0_anchor_weight=64_s100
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
total_timesteps: 750000
seed: 100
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
out_dir: /work/main/runs
progress_bar: false
init_from: /work/main/runs/v1_dagger_anchor_ckpt_s800/model.zip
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
  anchor_weight: 64
- n_envs: 4
  env_kwargs:
    reference:
      type: family_mixture
      names:
      - slow_ramps
      - sine
      - chirp
      - random_walk
    opening_weight: 4
init_widen: false
anchor_weight: 16
residual: null
_provenance:
  plant_version: v1
  package_version: 0.2.0
  git_revision: 8297b0d6ca6fbae7185e43a7e16b597d25374c92
  train_wall_s: 368.6
  num_timesteps: 753664
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  numpy: 2.4.6
