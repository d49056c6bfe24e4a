# DIAGNOSTIC (needs a sensor the thesis's ECU did not use): v1_dagger_h16_l1_feat300_fine_big.yaml
# with the supply pressure observed (env option include_supply_pressure: the gauge supply pressure
# over its nominal 7.2 bar, read exactly once per episode, as a truck's air-tank pressure sensor
# could give it). Why: the oracle with only the supply pressure nominal loses most of its lead
# (validation 0.791 / 464 against 0.371 / 276, docs/validation_features/
# oracle_fine_nominal_supply_pressure/), and the identification study (docs/identification/) finds
# that the students' observation does not reveal it (R^2 about 0). Same seed and recipe as the plain
# student, so the two validations are paired. Not shippable as a thesis-input agent.
name: v1_dagger_h16_l1_feat300_fine_big_psup
env_id: PneumoActuatorRandomized-v1
env_kwargs:
  reference: {type: family_mixture}
  episode_steps: 1500
  max_episode_steps: 1500
  history: 16
  include_coil_resistance: true
  include_supply_pressure: true
  error_weight: 100.0
  opening_weight: 2.0
n_envs: 16
seed: 40000
oracle: {fine_band: [0.15, 0.40, 0.01], opening_weight: 0.01}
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
