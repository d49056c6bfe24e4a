# v1_dagger_h16_l1_feat300_ramp_big_ppo_kl_mix_std_anchor_fw8.yaml (the shipped
# v1_dagger_anchor_ppo's recipe) trained on all eight of the suite's plant sets in equal shares
# (TRAIN seeds, as always), where the recipe saw only "default" and its corner "harsh".
# Why, on validation (seeds 9000-9002, docs/validation_features/..._anchor_fw and validation_rff):
# the recipe's error on nominal, 0.468 %, is barely below its 0.508 on default, while the
# controllers, tuned on nominal, reach 0.385-0.395 there (gain-scheduled P, P + FF, resistance
# FF); the one-factor sets (coils, diode, spread, supply) lie between nominal and the corner.
name: v1_dagger_h16_l1_feat300_ramp_big_ppo_kl_mix_std_anchor_fw8_sets
algo: ppo
env_id: PneumoActuatorRandomized-v1
vec_env: native
env_kwargs:
  reference: {type: family_mixture}
  randomization:  # the suite's eight plant sets, one eighth of the episodes each
    mixture:
      - {plant_set: nominal, weight: 0.125}
      - {plant_set: default, weight: 0.125}
      - {plant_set: harsh, weight: 0.125}
      - {plant_set: cold_coils, weight: 0.125}
      - {plant_set: hot_coils, weight: 0.125}
      - {plant_set: diode, weight: 0.125}
      - {plant_set: spread, weight: 0.125}
      - {plant_set: low_supply, weight: 0.125}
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
