# v1_dagger_h16_l1_feat300_ramp_big_ppo_kl_mix_std.yaml (PPO from the ramp oracle's student, which
# observes the last 2 references) with an opening price per reference family (TrainConfig.env_groups),
# as configs/agents/v1_dagger_h16_l1_feat300_fine_big_ppo_kl_mix_std_fw.yaml did for the held
# student, at half its price: in slow_ramps, sine, chirp and random_walk (the reference seldom holds
# still) one opening costs 0.5 (2x the swept 0.25; the _fw recipe's 4x cut openings there but cost
# error in every family); the other four families keep the swept weight. Half the envs each.
# Why, on validation only: on the sine seeds 9010-9029 (nominal/default/harsh,
# docs/validation_features/oracle_ramp_wopen_sine_9010) the ramp recipe's seed 100 has 0.69 % error
# against PID's 1.60 % but as many openings (1162 against 1127 per min), significantly more in 1 of
# the 3 cells. The policy is not told the family; with the reference history it can see the rate.
name: v1_dagger_h16_l1_feat300_ramp_big_ppo_kl_mix_std_fw2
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
init_log_std: -2.5  # agents/train.py: the loaded policy explores with std exp(-2.5) = 0.082
env_groups:  # n_envs 8: four at the swept weight, four at 0.5 on the families whose reference keeps moving
  - n_envs: 4
    env_kwargs:
      reference: {type: family_mixture, names: [driving_thesis, driving_smooth, step_ladder, end_stop_holds]}
  - n_envs: 4
    env_kwargs:
      reference: {type: family_mixture, names: [slow_ramps, sine, chirp, random_walk]}
      opening_weight: 0.5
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
