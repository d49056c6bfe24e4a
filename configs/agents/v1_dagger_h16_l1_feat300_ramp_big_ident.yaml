# v1_dagger_h16_l1_feat300_ramp_big.yaml (the student the shipped v1_dagger_anchor_ppo and
# v1_dagger_polish_ppo descend from), same teacher, seed and data, with the long-window
# identification filter observed (env option identification_window: 500 steps = 10 s; 5 more
# inputs: the least-squares fill and vent gains per unit duty, each valve's share of driven
# steps and the mean measured error; pneumo_env/envs/kernels.py update_identification).
# Why, from validation: the shipped polish loses accuracy to the resistance feedforward on the
# nominal, spread, low_supply and cold_coils sets, rising with one compromise over its
# training plants (ahead with ripple on the strong ones, behind on harsh;
# scripts/tracking_bias.py), and the 16-period history cannot tell a nominal plant from a
# weak one (R^2 ~ 0 for the supply pressure, valve spread and friction from one observation,
# scripts/identify_parameters.py). Compared on validation with the student without it.
name: v1_dagger_h16_l1_feat300_ramp_big_ident
env_id: PneumoActuatorRandomized-v1
env_kwargs:
  reference: {type: family_mixture}
  episode_steps: 1500
  max_episode_steps: 1500
  history: 16
  reference_history: 2
  identification_window: 500
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2.0
n_envs: 16
seed: 40000
oracle: {fine_band: [0.15, 0.40, 0.01], opening_weight: 0.01, horizon: 3, reference_model: ramp}
iterations: 12
steps_per_iteration: 3000
beta_decay: 0.5
epochs: 15
batch_size: 512
learning_rate: 0.001
loss: l1
features: {error_gain: 300.0, velocity_gain: 300.0}  # agents/features.py
policy_kwargs:
  net_arch: [256, 256]
  log_std_init: -1.5
value_warmup_steps: 2000
gamma: 0.98
out_dir: runs
