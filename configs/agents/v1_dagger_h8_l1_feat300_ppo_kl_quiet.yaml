# v1_dagger_h8_l1_feat300_ppo_kl_mix.yaml with a third of its training plants noise-free: on the
# validation split (seeds 9000-9002) the mix agents lose on error to the feedforward controllers only on
# the noise-free "nominal" plant (0.52 against 0.39-0.40 % of stroke), and every training plant of the
# mix had sensor noise (harsh always, default uniform 0-0.5 %). The quiet member is "default" with its
# noise and friction ranges removed; it is not one of the named plant sets.
# v1_dagger_h8_l1_feat_ppo_kl_mix.yaml from the gain-300 student (configs/agents/v1_dagger_h8_l1_feat300.yaml).
# v1_dagger_h8_l1_ppo_kl_mix.yaml started from the L1 student with magnified-error inputs
# (configs/agents/v1_dagger_h8_l1_feat.yaml, agents/features.py); everything else the same.
# v1_dagger_h8_ppo_kl_mix.yaml started from the L1-regressed DAgger student (configs/agents/v1_dagger_h8_l1.yaml:
# the oracle's conditional median, validation 0.646 / 302 against the MSE student's 0.691 / 340).
# v1_dagger_h8_ppo_kl.yaml trained (and validated on its learning curve) on a plant-set mixture:
# half the episodes from the "default" set, half from "harsh" (hot coils, diodes, spread, low
# supply, high friction and noise at once), where the shipped agent opens more than PID.
# v1_dagger_h8_ppo with a KL-limited update (target_kl): training seed 200 of the unlimited config
# diverged after 1.1 M steps (held-out weighted error 0.8 -> 22 %, runs/v1_dagger_h8_ppo__opening_weight=0.5_s200).
# Oracle-guided RL: PPO fine-tuning of the DAgger student (configs/agents/v1_dagger_h8.yaml,
# python -m agents.imitate; its critic warmed up on the student's own returns) on the suite's
# TRAIN split with the reward in % of stroke (see v1_residual_fuzzy.yaml), on the native
# batched vector env. Same env and reward as v1_ppo_scratch, 8 past positions and actions; a lower step size
# and a small policy std (the student's log_std -1.5) so the first updates do not undo it.
name: v1_dagger_h8_l1_feat300_ppo_kl_quiet
algo: ppo
env_id: PneumoActuatorRandomized-v1
vec_env: native
env_kwargs:
  reference: {type: family_mixture}
  randomization:  # "default", its all-extremes corner "harsh", and default's parts on a quiet bench
    mixture:
      - {plant_set: default, weight: 0.4}
      - {plant_set: harsh, weight: 0.3}
      - randomization:  # default's coils, diodes, spread and supply; no sensor noise, nominal friction
          supply_coil_temperature_c: [-20.0, 120.0]
          exhaust_coil_temperature_c: [-20.0, 120.0]
          supply_diode_probability: 0.5
          exhaust_diode_probability: 0.5
          discharge_coefficient_spread: 0.1
          spring_preload_spread: 0.1
          coil_resistance_spread: 0.1
          supply_pressure_pa: [7.0e+5, 8.5e+5]
          sensor_noise_std: [0.0, 0.0]
        weight: 0.3
  episode_steps: 1500
  max_episode_steps: 1500
  history: 8
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2.0
n_envs: 8
total_timesteps: 1500000
seed: 100
init_from: runs/v1_dagger_h8_l1_feat300/model.zip
eval_env_id: PneumoActuatorRandomized-v1
eval_env_kwargs:
  reference: {type: family_mixture}
  randomization:  # "default", its all-extremes corner "harsh", and default's parts on a quiet bench
    mixture:
      - {plant_set: default, weight: 0.4}
      - {plant_set: harsh, weight: 0.3}
      - randomization:  # default's coils, diodes, spread and supply; no sensor noise, nominal friction
          supply_coil_temperature_c: [-20.0, 120.0]
          exhaust_coil_temperature_c: [-20.0, 120.0]
          supply_diode_probability: 0.5
          exhaust_diode_probability: 0.5
          discharge_coefficient_spread: 0.1
          spring_preload_spread: 0.1
          coil_resistance_spread: 0.1
          supply_pressure_pa: [7.0e+5, 8.5e+5]
          sensor_noise_std: [0.0, 0.0]
        weight: 0.3
  episode_steps: 1500
  max_episode_steps: 1500
  history: 8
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
  net_arch: [128, 128]
  log_std_init: -1.5
out_dir: runs
progress_bar: false
