# The opening-weight-0.5 trial of the v1_dagger_h8_ppo sweep (python -m agents.sweep --config
# configs/agents/v1_dagger_h8_ppo.yaml --grid opening_weight=0.5,1 --seeds 100 --ray), continued
# for 1.5 M more steps: on the validation seeds its final model was more accurate than its
# best-evaluated one, so the run had not converged.
name: v1_dagger_h8_ppo_w05_long
algo: ppo
env_id: PneumoActuatorRandomized-v1
vec_env: native
env_kwargs:
  reference: {type: family_mixture}
  episode_steps: 1500
  max_episode_steps: 1500
  history: 8
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 0.5
n_envs: 8
total_timesteps: 1500000
seed: 200
init_from: runs/v1_dagger_h8_ppo__opening_weight=0.5_s100/model.zip
eval_env_id: PneumoActuatorRandomized-v1
eval_env_kwargs:
  reference: {type: family_mixture}
  episode_steps: 1500
  max_episode_steps: 1500
  history: 8
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 0.5
eval_seeds: [20000, 20001, 20002, 20003, 20004]
eval_every: 100000
checkpoint_every: 500000
algo_kwargs:
  learning_rate: 0.0001
  n_steps: 512
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
policy_kwargs:  # the student's (init_from keeps its network)
  net_arch: [128, 128]
  log_std_init: -1.5
out_dir: runs
progress_bar: false
