# Residual PPO on fuzzy-I (thesis 6.4): as ppo_residual_fuzzy.yaml (a correction of at most
# ±0.3 duty, mixture of random steps and driving-case pieces, PPO hyperparameters of
# ppo_randomized.yaml) with opening weight 0.03 instead of 0.05, spending some of the openings
# ppo_residual_fuzzy saves on accuracy, and training seeds clear of the evaluation seeds.
name: ppo_residual_fuzzy_w03
algo: ppo
env_id: PneumoActuatorRandomized-v0
env_kwargs:
  history: 4
  include_coil_resistance: true
  opening_weight: 0.03
  reference:
    type: mixture
    generators: [{type: random_steps}, {type: driving_case, random_start: true}]
n_envs: 4
total_timesteps: 2000000
seed: 100   # training envs 100..103: disjoint from the evaluation seeds 0-4 and 10000+
normalize_obs: false
eval_env_id: PneumoActuatorRandomized-v0
eval_env_kwargs: {history: 4, include_coil_resistance: true, opening_weight: 0.03}
eval_seeds: [10000, 10001, 10002, 10003, 10004]
eval_every: 50000
checkpoint_every: 500000
residual: {base: fuzzy_i, scale: 0.3}
algo_kwargs:
  learning_rate: 0.0003
  n_steps: 512
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
policy_kwargs:
  net_arch: [64, 64]
  log_std_init: -1.0   # exploration std 0.37 × 0.3 = 0.11 duty around the baseline
out_dir: runs
progress_bar: true
