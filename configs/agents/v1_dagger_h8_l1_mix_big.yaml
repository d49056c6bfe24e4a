# v1_dagger_h8_l1_mix.yaml with more student and more data: a 256 x 256 actor, 12 DAgger
# iterations (576 k samples) and 15 epochs per iteration.
name: v1_dagger_h8_l1_mix_big
env_id: PneumoActuatorRandomized-v1
env_kwargs:
  reference: {type: family_mixture}
  randomization:  # half the episodes from "default", half from its all-extremes corner "harsh"
    mixture:
      - {plant_set: default, weight: 0.5}
      - {plant_set: harsh, weight: 0.5}
  episode_steps: 1500
  max_episode_steps: 1500
  history: 8
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2.0
n_envs: 16
seed: 40000
oracle: {}
iterations: 12
steps_per_iteration: 3000
beta_decay: 0.5
epochs: 15
batch_size: 512
learning_rate: 0.001
loss: l1
policy_kwargs:
  net_arch: [256, 256]
  log_std_init: -1.5
value_warmup_steps: 2000
gamma: 0.98
out_dir: runs
