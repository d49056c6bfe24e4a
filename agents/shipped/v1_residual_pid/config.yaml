# Frozen by scripts/ship_agents.py from runs/v1_residual_pid__opening_weight=2_s100:
# the resolved training config, with the residual base controller's full config.
# Do not edit (manifest.json pins it).
name: v1_residual_pid__opening_weight=2_s100
algo: ppo
env_id: PneumoActuatorRandomized-v1
env_kwargs:
  reference:
    type: family_mixture
  episode_steps: 1500
  max_episode_steps: 1500
  history: 4
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2
n_envs: 8
vec_env: dummy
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
  history: 4
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2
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
out_dir: /work/main/runs
progress_bar: false
init_from: null
residual:
  base: pid
  scale: 0.2
  base_config:
    gain_supply: 11.155826264540359
    gain_exhaust: 12.998130054558212
    derivative_time_supply_s: 0.018690941674312223
    derivative_time_exhaust_s: 0.013203741691391416
    deadband: 0.004774233187377564
    integral:
      tolerance: 0.004006421755023097
      outer_limit: 0.06327544613434836
      gain_supply: 18.760589531268575
      gain_exhaust: 36.091297542923606
  error_gain: 0.0
_provenance:
  plant_version: v1
  package_version: 0.1.0
  git_revision: 39c470fa6632e6944c021b4cb23a25573162a48e
  train_wall_s: 1100.7
  num_timesteps: 1507328
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  numpy: 2.4.6
