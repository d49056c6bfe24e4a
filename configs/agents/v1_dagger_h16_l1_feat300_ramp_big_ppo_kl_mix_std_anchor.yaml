# v1_dagger_h16_l1_feat300_ramp_big_ppo_kl_mix_std.yaml (PPO from the ramp oracle's student) anchored to
# that student (TrainConfig.anchor_weight, agents/anchor.py): the training reward pays
# anchor_weight * |a - a_student(obs)| for leaving it. Why, on validation only
# (docs/validation_features/feat300_ramp_h16_big_student, feat300_ramp_h16_big_ppo_std): PPO from the
# student cut openings on the moving references but raised them where the student was already good,
# step_ladder 69 -> 94-124 and end_stop_holds 47 -> 85-161 per min, with more error in every family.
# The anchor should keep the student where leaving it does not pay. anchor_weight is swept
# (python -m agents.sweep ... --grid opening_weight=0.25 anchor_weight=1,4 --seeds 100).
name: v1_dagger_h16_l1_feat300_ramp_big_ppo_kl_mix_std_anchor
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
anchor_weight: 1.0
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
