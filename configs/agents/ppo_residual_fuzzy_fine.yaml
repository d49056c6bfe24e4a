# Residual PPO on fuzzy-I (thesis 6.4) that sees its error magnified: as
# ppo_residual_fuzzy_mix_accurate.yaml plus the observation tanh(50·(r − y)) of the current and
# the 4 past measurements (agents/residual.py, error_gain), opening weight 0.03, 2.5M steps.
name: ppo_residual_fuzzy_fine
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
total_timesteps: 2500000
seed: 100   # training envs 100..103: disjoint from the evaluation seeds 0-4 and 10000+
normalize_obs: false
eval_env_id: PneumoActuatorRandomized-v0
eval_env_kwargs: {history: 4, include_coil_resistance: true, opening_weight: 0.03}
eval_seeds: [10000, 10001, 10002, 10003, 10004]
eval_every: 100000
checkpoint_every: 500000
residual: {base: fuzzy_i, scale: 0.2, error_gain: 50}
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
  net_arch: [64, 64]
  log_std_init: -1.5   # exploration std 0.22 × 0.2 = 0.045 duty around the baseline
out_dir: runs
progress_bar: true
