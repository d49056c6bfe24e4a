# Frozen by scripts/ship_agents.py from runs/ppo_residual_fuzzy_mix_accurate:
# the resolved training config, with the residual base controller's full config.
# Do not edit (manifest.json pins it).
name: ppo_residual_fuzzy_mix_accurate
algo: ppo
env_id: PneumoActuatorRandomized-v0
env_kwargs:
  history: 4
  include_coil_resistance: true
  opening_weight: 0.02
  reference:
    type: mixture
    generators:
    - type: random_steps
    - type: driving_case
      random_start: true
n_envs: 4
total_timesteps: 3000000
seed: 100
normalize_obs: false
eval_env_id: PneumoActuatorRandomized-v0
eval_env_kwargs:
  history: 4
  include_coil_resistance: true
  opening_weight: 0.02
eval_seeds:
- 10000
- 10001
- 10002
- 10003
- 10004
eval_every: 100000
checkpoint_every: 500000
algo_kwargs:
  learning_rate: 0.0001
  n_steps: 1024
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
  log_std_init: -1.5
out_dir: runs
progress_bar: false
residual:
  base: fuzzy_i
  scale: 0.2
  base_config:
    e_zero: 0.0132
    e_medium:
    - 0.00504
    - 0.04869
    - 0.06792
    e_big:
    - 0.03415
    - 0.10241
    y_big:
    - 0.28694
    - 0.93582
    u_zero: 9.15805
    u_medium:
    - 12.21538
    - 18.08145
    - 33.85
    u_big:
    - 17.48364
    - 58.73007
    exhaust_output_scale: 1.51603
    e_range: 0.06
    map_errors: 25
    map_positions: 11
    integral:
      tolerance: 0.00288
      outer_limit: 0.12556
      gain_supply: 9.74888
      gain_exhaust: 8.57409
  error_gain: 0.0
_provenance:
  train_wall_s: 2468.0
  num_timesteps: 3002368
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  numpy: 2.4.6
