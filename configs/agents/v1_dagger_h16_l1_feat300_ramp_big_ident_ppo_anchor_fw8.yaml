# The recipe of the shipped v1_dagger_anchor_ppo (v1_dagger_h16_l1_feat300_ramp_big_ppo_kl_mix_std_anchor_fw8.yaml,
# run with --grid opening_weight=0.25) from the student that observes the identification
# filter (v1_dagger_h16_l1_feat300_ramp_big_ident.yaml: identification_window 500), anchored to
# that student. Everything else is the recipe's, so the difference is the filter's.
#   python -m agents.sweep --config configs/agents/v1_dagger_h16_l1_feat300_ramp_big_ident_ppo_anchor_fw8.yaml \
#     --grid opening_weight=0.25 --seeds 100 200 --ray
# Rule fixed before the runs (2026-12-25): the seed with more family means better on both
# metrics than every controller on the family validation set (seeds 9000-9004, all eight
# plant sets, 60 s per family; ties: less error) is polished with the shipped polish's
# settings (configs/agents/v1_dagger_anchor_ppo_polish.yaml with lr 2e-5, beta 16, holding
# envs' beta 64, moving price 4.0); the polish goes on TEST and is shipped only if on family
# validation it is better on both than every controller in 8 of 8 family means and either
# has more than 1 significant family or error <= 0.521 % at <= 372 openings per min (the
# shipped v1_dagger_polish_ppo there: 0.521 / 372, 8 of 8, 1 significant).
name: v1_dagger_h16_l1_feat300_ramp_big_ident_ppo_anchor_fw8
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
  identification_window: 500
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2.0
n_envs: 8
total_timesteps: 1500000
seed: 100
init_from: runs/v1_dagger_h16_l1_feat300_ramp_big_ident/model.zip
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
  identification_window: 500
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
