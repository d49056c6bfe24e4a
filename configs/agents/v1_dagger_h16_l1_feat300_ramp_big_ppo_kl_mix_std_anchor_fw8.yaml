# v1_dagger_h16_l1_feat300_ramp_big_ppo_kl_mix_std_anchor.yaml (PPO from the ramp student, anchored
# to it, anchor_weight 4) with one opening priced 2.0 on the families whose reference keeps moving
# (slow_ramps, sine, chirp, random_walk; 8x the swept 0.25; TrainConfig.env_groups, half the envs).
# Why, on validation only: with the reward's error_weight 100, a 1 % error held one period costs 1.0
# and one opening 0.25; on the sines every policy pulses in about 40 % of the periods, so cutting a
# third of the openings saves 0.03 per period at 0.25 and pays for almost no error. The anchored
# runs (validation docs/validation_features/feat300_ramp_h16_big_ppo_std_anchor*) kept the
# student's few openings on step_ladder / end_stop_holds and its many on the sines; the _fw2
# price (0.5, no anchor) did not cut the sine openings. The anchor holds the families whose
# price is unchanged; the high price acts on the moving ones.
# The shipped v1_dagger_anchor_ppo is `python -m agents.sweep --config <this> --grid
# opening_weight=0.25 --seeds 100` (run ..._fw8__opening_weight=0.25_s100): the grid sets the
# top-level and eval prices to 0.25. `agents.train --config <this>` as written prices the holding
# families at 2.0 as well, which is not the recipe (a later run copied that by mistake:
# docs/agents.md, "A residual student of the resistance feedforward").
name: v1_dagger_h16_l1_feat300_ramp_big_ppo_kl_mix_std_anchor_fw8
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
  opening_weight: 2.0
n_envs: 8
total_timesteps: 1500000
seed: 100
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
