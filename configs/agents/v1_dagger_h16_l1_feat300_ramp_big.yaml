# v1_dagger_h16_l1_feat300_fine_big.yaml with the ramp-planning oracle as teacher
# (configs/oracle/oracle_ramp_h3.yaml: the fine-band oracle planning 3 periods ahead for the
# reference extrapolated at the minmod rate of its last two changes, instead of 8 periods for the
# present reference held) and the last 2 references observed (reference_history: 2, the
# information that rate is made of). On validation (seeds 9000-9002, nominal/default/harsh, six
# non-driving families) that teacher has 0.498 % / 293 openings per min against the fine-band
# oracle's 0.517 / 316, and 0.41 / 687 against 0.47 / 771 on chirp
# (docs/validation_features/oracle_ramp/).
name: v1_dagger_h16_l1_feat300_ramp_big
env_id: PneumoActuatorRandomized-v1
env_kwargs:
  reference: {type: family_mixture}
  episode_steps: 1500
  max_episode_steps: 1500
  history: 16
  reference_history: 2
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
