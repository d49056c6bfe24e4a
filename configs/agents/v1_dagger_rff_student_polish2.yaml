# A second polish round from runs/v1_dagger_rff_student_polish (the polish's settings applied to
# the residual student: family validation 0.488 / 435, against the student's 0.481 / 457 and the
# shipped polish's 0.521 / 372; 4 of 8 family means better on both than every controller, the
# misses all openings against PID: driving_smooth 241 / 215, sine 850 / 824, chirp 1040 / 897,
# random_walk 742 / 657 per min). It has error to spare there (sine 0.44 against the resistance
# feedforward's 0.56, random_walk 0.47 / 0.56, driving_smooth 0.26 / fuzzy-I's 0.33), so this
# round prices the opening higher: the moving families' at 8 (was 4), and a swept holding price
# 0.25 (unchanged) or 0.5 (for driving_smooth); PPO from that agent anchored to itself, the rest
# as before (lr 2e-5, beta 128 holding / 32 moving per unit residual = 64 / 16 per unit duty,
# 750 k steps, seed 100). Run:
#   python -m agents.sweep --config configs/agents/v1_dagger_rff_student_polish2.yaml \
#     --grid env_groups.0.env_kwargs.opening_weight=0.25,0.5 --seeds 100
# Rule, fixed before it runs, family validation set only (seeds 9000-9004 x 8 plant sets x 8
# families, 3000 steps): a run goes to TEST only if all 8 family means are better on both than
# every controller there AND it either beats the shipped v1_dagger_polish_ppo on both suite means
# (0.521 / 372) or has more families significantly better on both than the shipped polish's 1;
# if both runs qualify, the one with less suite-mean error. Shipped only if, on TEST (40 seeds),
# it is ahead of the shipped polish in more cells better on both than every controller in the mean
# (18 of 64) — otherwise reported, not shipped.
#
# Follow-up, written after the two runs above (family validation 0.573 / 382 and 0.564 / 382: the
# openings fell below PID's on sine and random_walk, but error rose on every family, most on
# the holding group's driving_smooth, 0.26 -> 0.41 / 0.33) and before these run: hold the holding
# group harder while the moving price rises less or the same,
#   python -m agents.sweep --config configs/agents/v1_dagger_rff_student_polish2.yaml \
#     --grid env_groups.0.anchor_weight=256 env_groups.1.env_kwargs.opening_weight=6,8 \
#     --seeds 100 --name v1_dagger_rff_student_polish2_hold
# (256 per unit residual = 128 per unit duty on the holding envs, twice the polish's; holding price
# 0.25). The same rule as above, on the same family validation set.
name: v1_dagger_rff_student_polish2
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
  opening_weight: 0.25
n_envs: 8
total_timesteps: 750000
seed: 100
init_from: runs/v1_dagger_rff_student_polish/model.zip
residual: {base: resistance_feedforward, scale: 2.0}  # the start's
anchor_weight: 32.0  # the polish's 16 per unit duty, on the moving families' envs
env_groups:  # n_envs 8: four at the recipe's 0.25, four at the swept price on the families whose reference keeps moving
  - n_envs: 4
    env_kwargs:
      reference: {type: family_mixture, names: [driving_thesis, driving_smooth, step_ladder, end_stop_holds]}
    anchor_weight: 128.0  # the polish's 64 per unit duty
  - n_envs: 4
    env_kwargs:
      reference: {type: family_mixture, names: [slow_ramps, sine, chirp, random_walk]}
      opening_weight: 8.0  # the first round's 4.0, doubled
init_log_std: -3.2  # residual std 0.041 = 0.082 of duty, the polish's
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
  learning_rate: 0.00002  # the polish's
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
