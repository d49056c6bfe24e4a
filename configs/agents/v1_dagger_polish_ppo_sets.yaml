# Second polish, on all eight plant sets: PPO from the shipped v1_dagger_polish_ppo
# (runs/v1_dagger_anchor_ppo_polish__learning_rate=2e-05_anchor_weight=16_g1_opening_weight=4_g0_anchor_weight=64_s100),
# anchored to itself, with that polish's settings (learning rate 2e-5, beta 16, 64 on the
# holding families' envs, the opening on the moving families priced 4.0), 750k more steps,
# but with one eighth of the training episodes from each of the suite's eight plant sets
# (TRAIN seeds; the first polish saw only "default" and "harsh").
# Why (docs/agents.md, "A second polish, on all eight plant sets"): on TEST the shipped polish
# has more error than the resistance feedforward in most cells of the plant sets it was not
# trained on (nominal, spread, low_supply, cold_coils: +0.0 to +0.15 % of stroke) and much
# less on the two it was (default, harsh). An agent trained from scratch on all eight sets
# did not gain on nominal (docs/agents.md, "All eight plant sets in training"); this asks
# whether a small, anchored step from the polished agent does. Chosen on the family
# validation set only (seeds 9000-9004, all eight plant sets, 60 s per family).
#   python -m agents.sweep --config configs/agents/v1_dagger_polish_ppo_sets.yaml --seeds 100 200 --ray
name: v1_dagger_polish_ppo_sets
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
  opening_weight: 0.25
n_envs: 8
total_timesteps: 750000
seed: 100
init_from: runs/v1_dagger_anchor_ppo_polish__learning_rate=2e-05_anchor_weight=16_g1_opening_weight=4_g0_anchor_weight=64_s100/model.zip
anchor_weight: 16.0
env_groups:  # n_envs 8: four on the holding families (anchor 64), four on the moving ones (price 4.0)
  - n_envs: 4
    anchor_weight: 64.0
    env_kwargs:
      reference: {type: family_mixture, names: [driving_thesis, driving_smooth, step_ladder, end_stop_holds]}
  - n_envs: 4
    env_kwargs:
      reference: {type: family_mixture, names: [slow_ramps, sine, chirp, random_walk]}
      opening_weight: 4.0  # as the first polish (the recipe: 2.0)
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
  learning_rate: 0.00002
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
