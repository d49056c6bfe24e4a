# Partial observability: the coil temperatures, the diode and the spread are hidden, so
# residual RecurrentPPO (sb3-contrib, an LSTM actor and critic) on fuzzy-I, with the env,
# observation (4 past positions and actions, the coil resistances) and reward of
# v1_residual_fuzzy.yaml (whose header explains the reward and the TRAIN-split data). Fewer
# steps than the MLP runs (1 M): an LSTM step costs several times an MLP step on this CPU.
name: v1_residual_fuzzy_lstm
algo: recurrent_ppo
env_id: PneumoActuatorRandomized-v1
env_kwargs:
  reference: {type: family_mixture}
  episode_steps: 1500
  max_episode_steps: 1500
  history: 4
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2.0
n_envs: 8
total_timesteps: 1000000
seed: 100
normalize_obs: false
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
checkpoint_every: 500000
residual: {base: fuzzy_i, scale: 0.2}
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
  net_arch: [64, 64]
  lstm_hidden_size: 64
  log_std_init: -1.5
out_dir: runs
progress_bar: false
