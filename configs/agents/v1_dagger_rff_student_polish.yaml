# The shipped polish's settings (lr 2e-5, beta 64 holding / 16 moving per unit duty, the moving
# families' opening at 4.0, the holding families' at 0.25, 750 k steps, seed 100) applied directly
# to the 12-iteration residual student of the resistance feedforward
# (runs/v1_dagger_h16_l1_feat300_ramp_big_rff_it12), skipping the lr-1e-4 `_fw8` stage.
# Why: that stage, from the residual student and from the plain one, wanders — its held-out return
# swings between evaluations 100 k steps apart (by up to 190 and 270, measured after), and the family validation of the
# residual stage's checkpoints reads 0.551 / 401 (500 k), 0.522 / 366 (1 M), 0.523 / 400 (1.5 M);
# the polish's fifth of the learning rate is what kept the holding families' accuracy
# (docs/agents.md). The student's edge (0.481 / 457 against the plain student's 0.485 / 479) did
# not survive that stage. Written before it runs; rule, family validation set only: on to TEST
# only if it beats the shipped v1_dagger_polish_ppo on both suite means (0.521 / 372) with all 8
# family means better on both than every controller. Run:
#   python -m agents.train --config configs/agents/v1_dagger_rff_student_polish.yaml
name: v1_dagger_rff_student_polish
algo: ppo
env_id: PneumoActuatorRandomized-v1
vec_env: dummy  # a residual agent runs its base controller in Python (TrainConfig.vec_env)
env_kwargs:
  reference: {type: family_mixture}
  randomization:  # half the episodes from "default", half from its all-extremes corner "harsh"
    mixture:
      - {plant_set: default, weight: 0.5}
      - {plant_set: harsh, weight: 0.5}
  episode_steps: 1500
  max_episode_steps: 1500
  history: 16
  reference_history: 2
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 0.25
n_envs: 8
total_timesteps: 750000
seed: 100
init_from: runs/v1_dagger_h16_l1_feat300_ramp_big_rff_it12/model.zip
residual: {base: resistance_feedforward, scale: 2.0}  # the student's
anchor_weight: 32.0  # the polish's 16 per unit duty, on the moving families' envs
env_groups:  # n_envs 8: four at the recipe's 0.25, four at the swept price on the families whose reference keeps moving
  - n_envs: 4
    env_kwargs:
      reference: {type: family_mixture, names: [driving_thesis, driving_smooth, step_ladder, end_stop_holds]}
    anchor_weight: 128.0  # the polish's 64 per unit duty
  - n_envs: 4
    env_kwargs:
      reference: {type: family_mixture, names: [slow_ramps, sine, chirp, random_walk]}
      opening_weight: 4.0  # the polish's
init_log_std: -3.2  # residual std 0.041 = 0.082 of duty, the polish's
eval_env_id: PneumoActuatorRandomized-v1
eval_env_kwargs:
  reference: {type: family_mixture}
  randomization:  # half the episodes from "default", half from its all-extremes corner "harsh"
    mixture:
      - {plant_set: default, weight: 0.5}
      - {plant_set: harsh, weight: 0.5}
  episode_steps: 1500
  max_episode_steps: 1500
  history: 16
  reference_history: 2
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 0.25
eval_seeds: [20000, 20001, 20002, 20003, 20004]
eval_every: 100000
checkpoint_every: 500000
algo_kwargs:
  learning_rate: 0.00002  # the polish's
  n_steps: 512
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  target_kl: 0.02  # stop an update early when its KL from the old policy exceeds 0.02
policy_kwargs:  # the agent's (init_from keeps its network and its magnified-error inputs)
  net_arch: [256, 256]
  log_std_init: -1.5
out_dir: runs
progress_bar: false
