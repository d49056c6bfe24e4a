# v1_dagger_h8_l1.yaml with the data collected on the plant-set mixture the PPO stage trains on
# (v1_dagger_h8_ppo_kl_mix.yaml): each episode's plant from "default" or "harsh" with probability 1/2.
name: v1_dagger_h8_l1_mix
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
iterations: 8
steps_per_iteration: 3000
beta_decay: 0.5
epochs: 10
batch_size: 512
learning_rate: 0.001
loss: l1
policy_kwargs:
  net_arch: [128, 128]
  log_std_init: -1.5
value_warmup_steps: 2000
gamma: 0.98
out_dir: runs
