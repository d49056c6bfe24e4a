# SAC from scratch on the suite's TRAIN split with the reward in % of stroke (see
# v1_residual_fuzzy.yaml). SAC is update-bound (~80 steps/s here): 60k steps.
name: v1_sac_scratch
algo: sac
env_id: PneumoActuatorRandomized-v1
env_kwargs:
  reference: {type: family_mixture}
  episode_steps: 1500
  max_episode_steps: 1500
  history: 4
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2.0
n_envs: 1
total_timesteps: 60000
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
eval_every: 10000
checkpoint_every: 0
algo_kwargs:
  learning_rate: 0.0003
  buffer_size: 200000
  learning_starts: 2000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
policy_kwargs:
  net_arch: [64, 64]
out_dir: runs
progress_bar: false
