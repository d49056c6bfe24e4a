# The anchored PPO stage of the shipped v1_dagger_anchor_ppo
# (v1_dagger_h16_l1_feat300_ramp_big_ppo_kl_mix_std_anchor_fw8.yaml) from the 12-iteration residual
# student of the resistance feedforward (runs/v1_dagger_h16_l1_feat300_ramp_big_rff_it12), with the
# same residual; the anchor weight and the exploration std converted so that they act on the
# applied duty as in the recipe (scale 2: one unit of residual is two of duty). Run because that
# student met the rule fixed before it ran (docs/agents.md, "A residual student of the resistance
# feedforward": family validation 0.481 / 457 against the plain student's 0.485 / 479). The rule
# for this stage, fixed before it runs: on to TEST only if it beats the shipped
# v1_dagger_polish_ppo on both suite means of the family validation set (0.521 / 372) with all 8
# family means better on both than every controller there.
#
# CORRECTION (2026-12-25, before the rerun): run as written (`python -m agents.train --config <this>`)
# it is NOT the recipe. The recipe's point (the shipped v1_dagger_anchor_ppo,
# runs/..._anchor_fw8__opening_weight=0.25_s100) came from `agents.sweep --grid opening_weight=0.25`,
# which sets the top-level env_kwargs and eval_env_kwargs opening price to 0.25, so the holding
# families (group 0) and the eval trained at 0.25; this file's 2.0 priced them 8x higher (and the
# eval return -1355 -> -1602 is on that price). The recipe's point from this student is
#   python -m agents.sweep --config <this> --grid opening_weight=0.25 --seeds 100
# (run ..._fw8__opening_weight=0.25_s100). Its rule, fixed before it runs, judged on the family
# validation set only (seeds 9000-9004 x 8 plant sets x 8 families, 3000 steps):
#  - TEST only if it beats the shipped v1_dagger_polish_ppo on both suite means (0.521 / 372) with
#    all 8 family means better on both than every controller (as above);
#  - otherwise the shipped polish's settings (lr 2e-5, beta 64 holding / 16 moving per unit duty,
#    the moving families' opening at 4.0, 750 k steps, seed 100) run from it only if it beats its
#    plain counterpart v1_dagger_anchor_ppo on both suite means there (0.513 / 391); that polish
#    then faces the TEST rule above.
name: v1_dagger_h16_l1_feat300_ramp_big_rff_it12_ppo_anchor_fw8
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
  opening_weight: 2.0
n_envs: 8
total_timesteps: 1500000
seed: 100
init_from: runs/v1_dagger_h16_l1_feat300_ramp_big_rff_it12/model.zip
anchor_weight: 8.0  # per unit of residual = 4 per unit of duty (scale 2), the fw8 recipe's
residual: {base: resistance_feedforward, scale: 2.0}  # the student's (agents/residual.py)
env_groups:  # n_envs 8: four at the swept weight, four at 2.0 on the families whose reference keeps moving
  - n_envs: 4
    env_kwargs:
      reference: {type: family_mixture, names: [driving_thesis, driving_smooth, step_ladder, end_stop_holds]}
  - n_envs: 4
    env_kwargs:
      reference: {type: family_mixture, names: [slow_ramps, sine, chirp, random_walk]}
      opening_weight: 2.0
init_log_std: -3.2  # residual std exp(-3.2) = 0.041, i.e. 0.082 of duty at scale 2, the recipe's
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
  opening_weight: 2.0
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
policy_kwargs:  # the student's (init_from keeps its network and its magnified-error inputs)
  net_arch: [256, 256]
  log_std_init: -1.5
out_dir: runs
progress_bar: false
