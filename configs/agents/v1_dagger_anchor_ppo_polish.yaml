# Polish of the front point v1_dagger_anchor_ppo (runs/..._anchor_fw8__opening_weight=0.25_s100,
# the recipe v1_dagger_h16_l1_feat300_ramp_big_ppo_kl_mix_std_anchor_fw8.yaml): PPO from that
# agent, anchored to it (a0 is now the agent itself, not the ramp student), 750k more steps,
# with the opening on the moving families priced above the recipe's 2.0. The defaults below
# are the first try (lr 1e-4, beta 4, price 3); the shipped v1_dagger_polish_ppo is
#   python -m agents.sweep --config configs/agents/v1_dagger_anchor_ppo_polish.yaml \
#     --grid algo_kwargs.learning_rate=0.00002 anchor_weight=16 \
#     env_groups.1.env_kwargs.opening_weight=4 env_groups.0.anchor_weight=64 --seeds 100 --ray
# (a fifth of the learning rate, beta 16, 64 on the holding families' envs, price 4.0), chosen
# from eight such runs on the family validation set docs/validation_families (seeds 9000-9004,
# all eight plant sets, 60 s per family): the only one better on both metrics than every
# controller in all eight family means there (docs/agents.md, "The goal per family, and
# polishing the front point").
# Why, on validation (seeds 9000-9002, nominal/default/harsh; docs/validation_rff for the
# controllers, docs/validation_features/feat300_ramp_h16_big_ppo_std_anchor_fw for the agent):
# in the family means it is better on both metrics than every controller except PID on the
# openings of random_walk, sine and chirp (+113, +21, +37 per min) and the resistance
# feedforward on the sine/chirp error; it has error to spare there against PID (0.6-0.9 % of
# stroke less). The TEST family table (README) shows the same random_walk gap to PID (626 vs
# 605 per min). A higher price on the moving families trades some of that error margin for
# openings; the anchor to the agent itself keeps the holding families where they are. The
# price is chosen on validation only.
name: v1_dagger_anchor_ppo_polish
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
init_from: runs/v1_dagger_h16_l1_feat300_ramp_big_ppo_kl_mix_std_anchor_fw8__opening_weight=0.25_s100/model.zip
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
