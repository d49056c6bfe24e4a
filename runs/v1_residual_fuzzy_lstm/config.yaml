name: v1_residual_fuzzy_lstm
algo: recurrent_ppo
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
n_envs: 8
vec_env: dummy
asymmetric_critic: false
total_timesteps: 1000000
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
eval_every: 100000
checkpoint_every: 500000
algo_kwargs:
  learning_rate: 0.0001
  n_steps: 512
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
policy_kwargs:
  net_arch:
  - 64
  - 64
  lstm_hidden_size: 64
  log_std_init: -1.5
out_dir: runs
progress_bar: false
init_from: null
residual:
  base: fuzzy_i
  scale: 0.2
  base_config:
    e_zero: 0.009714194884164374
    e_medium:
    - 0.0046837095348464235
    - 0.023108255829493368
    - 0.06666205007999661
    e_big:
    - 0.02144083261494361
    - 0.12354510585562423
    y_big:
    - 0.32330776256555416
    - 0.914720832839331
    u_zero: 15.008539141533275
    u_medium:
    - 20.69059631754999
    - 31.449253765471774
    - 43.82030359327161
    u_big:
    - 15.293983246092917
    - 83.08445251216625
    exhaust_output_scale: 1.159640342115679
    e_range: 0.06
    map_errors: 25
    map_positions: 11
    integral:
      tolerance: 0.0026230081967370707
      outer_limit: 0.08293803267714707
      gain_supply: 25.248598110054164
      gain_exhaust: 27.625843680655276
  error_gain: 0.0
_provenance:
  plant_version: v1
  package_version: 0.1.0
  git_revision: 9d0dcafc71375fafffb1f1d5d791620435fc595c
  train_wall_s: 1657.7
  num_timesteps: 1003520
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  numpy: 2.4.6
