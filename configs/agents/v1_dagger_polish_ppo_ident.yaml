# A second polish of the shipped v1_dagger_polish_ppo with the identification filter observed
# (identification_window 500): the network widened with zero weights for the 5 new entries
# (init_widen), so it starts as the shipped agent, anchored to it (the anchor reads the
# entries it was trained on), with the shipped polish's settings:
#   python -m agents.sweep --config configs/agents/v1_dagger_polish_ppo_ident.yaml \
#     --grid algo_kwargs.learning_rate=0.00002 anchor_weight=16 \
#     env_groups.1.env_kwargs.opening_weight=4 env_groups.0.anchor_weight=64 --seeds 100 200 --ray
# Why: the student with the filter traded a little error for openings and the PPO line from it
# fell behind the recipe without it (docs/agents.md, "A long-window identification filter"),
# but it also started from a different student; this starts from the front point itself.
# Rule fixed before the runs (2026-12-25): seed 100 is the candidate (200 for the spread); it
# goes on TEST and is shipped only if on the family validation set (seeds 9000-9004, all eight
# plant sets, 60 s per family) it is better on both metrics than every controller in 8 of 8
# family means and either has more than 1 significant family or error <= 0.521 % at <= 372
# openings per min (the shipped polish there: 0.521 / 372, 8 of 8, 1 significant).
name: v1_dagger_polish_ppo_ident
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
  opening_weight: 0.25
n_envs: 8
total_timesteps: 750000
seed: 100
init_from: runs/v1_dagger_anchor_ppo_polish__learning_rate=2e-05_anchor_weight=16_g1_opening_weight=4_g0_anchor_weight=64_s100/model.zip  # the shipped v1_dagger_polish_ppo
init_widen: true  # agents/widen.py: zero weights for the 5 identification entries; the anchor reads its own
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
  identification_window: 500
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
