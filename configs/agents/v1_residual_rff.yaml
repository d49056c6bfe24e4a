# Issue "Agents that generalise": residual PPO on the feedforward from the coil resistance (the
# most accurate controller on the suite, beyond the thesis), otherwise as v1_residual_fuzzy.yaml: trained on the benchmark
# suite's TRAIN split only — a mixture of all eight reference families (train member seeds,
# drawn per episode) on the "default" plant set — with a reward in the scoreboard's units:
#   r = -(100·|e| [% of stroke] + opening_weight·openings + 0.01·|u|)
# so one opening costs what opening_weight % of stroke held for one 20 ms period costs, and the
# mean reward is the linear scalarisation mean|e| + (opening_weight/3000)·openings/min of the
# scoreboard's two metrics: each opening weight is one point of the Pareto front
# (python -m agents.sweep --grid opening_weight=...). Validation (learning curve) on
# env seeds 20000-20004; the suite's TEST seeds (1000-1999) are never used in training.
name: v1_residual_rff
algo: ppo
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
total_timesteps: 1500000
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
residual: {base: resistance_feedforward, scale: 0.2}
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
  log_std_init: -1.5
out_dir: runs
progress_bar: false
