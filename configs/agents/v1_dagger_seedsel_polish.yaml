# Choosing the PPO stage's SEED on TRAIN seeds, then the shipped polish from the chosen one.
# Why: the shipped v1_dagger_anchor_ppo is seed 100 of the `_fw8` recipe (seeds 100-600), chosen
# on the validation seeds; its polish v1_dagger_polish_ppo was then judged on the same family
# validation set. A recipe that chooses its seed on TRAIN seeds leaves the validation set a
# judge only. Eight seeds of the one recipe exist: the `_fw8` runs
# runs/v1_dagger_h16_l1_feat300_ramp_big_ppo_kl_mix_std_anchor_fw8__opening_weight=0.25_s{100..600}
# and runs/v1_dagger_anchor_ckpt_s700, _s800 (the same recipe with checkpoints saved; final models).
# Written before the selection run; nothing below is tuned on family validation.
#
# Selection (scripts/select_checkpoint.py over the eight final models): TRAIN seeds
# 30000-30009 (TRAIN split; twice the 5 seeds of the checkpoint selection, which was a coarse
# ruler), all 8 families x 8 plant sets, 3000 steps, 640 episodes per policy, the five
# controllers on the same episodes; score = the cells (of 64) better on both metrics than every
# controller in the mean, ties by the families better on both in the mean, then by the lower
# suite-mean error. The top one is chosen.
# Judged on family validation (seeds 9000-9004, 8 x 8, 320 episodes; seeds 200-600 measured
# there for the first time, after the choice):
#   (a) the method: the rank correlation (Spearman) of the eight seeds between the selection
#       set and validation, by suite-mean error and by the cell count; the chosen seed against
#       seed 100 and against the mean of the eight, paired — reported whichever way;
#   (b) if the chosen seed is not 100, this config polishes it with the shipped polish's
#       settings (init_from set to the chosen run's model.zip before the run; polish seeds 100,
#       the candidate, and 200 for the spread):
#         python -m agents.sweep --config configs/agents/v1_dagger_seedsel_polish.yaml \
#           --grid algo_kwargs.learning_rate=0.00002 anchor_weight=16 \
#           env_groups.1.env_kwargs.opening_weight=4 env_groups.0.anchor_weight=64 --seeds 100 200 --ray
#       The candidate goes to TEST (seeds 1000-1039, beside docs/scoreboard_seeds40) only if it
#       beats the shipped v1_dagger_polish_ppo on both family-validation suite means
#       (0.521 / 372) with 8 of 8 family means better on both than every controller; it ships
#       only if on TEST it has more cells meeting the goal than v1_dagger_polish_ppo (18 of 64).
#   If the chosen seed is 100, its polish is the shipped v1_dagger_polish_ppo: nothing is run.
# The polish's own settings (the grid above) were chosen on family validation for seed 100
# (configs/agents/v1_dagger_anchor_ppo_polish.yaml); they are reused, not re-tuned.
name: v1_dagger_seedsel_polish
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
  opening_weight: 0.25
n_envs: 8
total_timesteps: 750000
seed: 100
init_from: runs/v1_dagger_anchor_ckpt_s800/model.zip  # the seed chosen on TRAIN seeds 30000-30009 (docs/selection_train/seeds_fw8/selection.json)
anchor_weight: 4.0
env_groups:  # n_envs 8: four at the recipe's 0.25, four at the swept price on the families whose reference keeps moving
  - n_envs: 4
    env_kwargs:
      reference: {type: family_mixture, names: [driving_thesis, driving_smooth, step_ladder, end_stop_holds]}
  - n_envs: 4
    env_kwargs:
      reference: {type: family_mixture, names: [slow_ramps, sine, chirp, random_walk]}
      opening_weight: 3.0  # swept 3, 4 (the recipe: 2.0)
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
  opening_weight: 0.25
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
  target_kl: 0.02  # stop an update early when its KL from the old policy exceeds 0.02
policy_kwargs:  # the agent's (init_from keeps its network and its magnified-error inputs)
  net_arch: [256, 256]
  log_std_init: -1.5
out_dir: runs
progress_bar: false
