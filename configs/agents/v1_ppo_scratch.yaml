# PPO from scratch (no base controller) on the suite's TRAIN split with the reward in % of
# stroke (see v1_residual_fuzzy.yaml), trained on the native batched vector env.
name: v1_ppo_scratch
algo: ppo
env_id: PneumoActuatorRandomized-v1
vec_env: native
env_kwargs:
  reference: {type: family_mixture}
  episode_steps: 1500
  max_episode_steps: 1500
  history: 4
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2.0
n_envs: 8
total_timesteps: 2000000
seed: 100
eval_env_id: PneumoActuatorRandomized-v1
eval_env_kwargs:
  reference: {type: family_mixture}
  episode_steps: 1500
  max_episode_steps: 1500
  history: 4
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2.0
eval_seeds: [20000, 20001, 20002, 20003, 20004]
eval_every: 100000
checkpoint_every: 1000000
algo_kwargs:
  learning_rate: 0.0003
  n_steps: 512
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
policy_kwargs:
  net_arch: [64, 64]
out_dir: runs
progress_bar: false
