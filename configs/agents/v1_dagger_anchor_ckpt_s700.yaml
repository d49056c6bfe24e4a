# The recipe of the shipped v1_dagger_anchor_ppo (the `_fw8` stage from the ramp student, as
# `python -m agents.sweep --config configs/agents/v1_dagger_h16_l1_feat300_ramp_big_ppo_kl_mix_std_anchor_fw8.yaml
# --grid opening_weight=0.25` ran it: top-level and eval price 0.25, moving families 2.0), at two
# new seeds (700, 800; 100-600 were run before), saving a checkpoint every 150 k steps, and
# the checkpoint CHOSEN ON A TRAIN-SIDE HELD-OUT SUITE instead of taking the last one.
# Why: this stage wanders. Its six seeds spread 0.506-0.620 % error on the usual validation
# subset, a run's checkpoints by up to 0.03 % and 35 openings per min on family validation
# (the residual stage: 0.551 / 401, 0.522 / 366, 0.523 / 400), and the 5-episode held-out
# return the trainer keeps (best_model.zip) picked the start itself in 5 of 8 runs. The shipped
# agent is the best of six seeds on the validation set, so part of its lead is that choice.
# A recipe that picks its own checkpoint on TRAIN seeds would not need the validation set to
# choose among seeds. Written before either run; nothing below is tuned on family validation.
#
# Selection (scripts/select_checkpoint.py, TRAIN seeds 30000-30004 — TRAIN split, not the
# trainer's eval seeds 20000-20004 —, all 8 families x 8 plant sets, 3000 steps, 320 episodes;
# the five controllers on the same episodes): candidates are the 10 checkpoints (150 k ... 1.5 M,
# the last one being model.zip); score = the cells (of 64) better on both metrics than every
# controller in the mean, ties by the families (8, pooled over plant sets) better on both in the
# mean, then by the lower suite-mean error.
# Judged on family validation (seeds 9000-9004, 8 x 8, 320 episodes):
#   (a) the method: selected minus final, paired, for each seed — reported whichever way;
#   (b) go on only if a selected checkpoint beats the shipped v1_dagger_anchor_ppo there on both
#       suite means (0.513 / 391): polish it with the shipped polish's settings
#       (configs/agents/v1_dagger_anchor_ppo_polish.yaml and its grid, same seed); that polish
#       goes to TEST only if it beats the shipped v1_dagger_polish_ppo on both family-validation
#       suite means (0.521 / 372) with 8 of 8 family means better on both than every controller.
# Run (the file was named v1_dagger_anchor_ckpt.yaml when the runs were made; renamed after,
# as the config tests ask the name to be the file's stem):
#   python -m agents.train --config configs/agents/v1_dagger_anchor_ckpt_s700.yaml
#   python -m agents.train --config configs/agents/v1_dagger_anchor_ckpt_s700.yaml --set seed=800 name=v1_dagger_anchor_ckpt_s800
name: v1_dagger_anchor_ckpt_s700
algo: ppo
env_id: PneumoActuatorRandomized-v1
vec_env: native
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
  opening_weight: 0.25  # what `--grid opening_weight=0.25` set for the shipped run
n_envs: 8
total_timesteps: 1500000
seed: 700
init_from: runs/v1_dagger_h16_l1_feat300_ramp_big/model.zip
anchor_weight: 4.0
env_groups:  # n_envs 8: four at the swept weight, four at 2.0 on the families whose reference keeps moving
  - n_envs: 4
    env_kwargs:
      reference: {type: family_mixture, names: [driving_thesis, driving_smooth, step_ladder, end_stop_holds]}
  - n_envs: 4
    env_kwargs:
      reference: {type: family_mixture, names: [slow_ramps, sine, chirp, random_walk]}
      opening_weight: 2.0
init_log_std: -2.5  # agents/train.py: the loaded policy explores with std exp(-2.5) = 0.082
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
  opening_weight: 0.25  # likewise
eval_seeds: [20000, 20001, 20002, 20003, 20004]
eval_every: 100000
checkpoint_every: 150000  # ten candidates for the selection below
algo_kwargs:
  learning_rate: 0.0001
  n_steps: 512
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  target_kl: 0.02  # stop an update early when its KL from the old policy exceeds 0.02
policy_kwargs:  # the student's (init_from keeps its network and its magnified-error inputs)
  net_arch: [256, 256]
  log_std_init: -1.5
out_dir: runs
progress_bar: false
