# The shipped polish's settings (v1_dagger_polish_ppo: v1_dagger_anchor_ppo_polish.yaml with
# --grid algo_kwargs.learning_rate=0.00002 anchor_weight=16 env_groups.1.env_kwargs.opening_weight=4
# env_groups.0.anchor_weight=64) from the residual agent
# runs/v1_dagger_h16_l1_feat300_ramp_big_rff_it12_ppo_anchor_fw8__opening_weight=0.25_s100 (the
# `_fw8` recipe from the 12-iteration residual student of the resistance feedforward), with its
# residual. The anchor weights and the exploration std are in units of the residual (scale 2: one
# unit of residual is two of duty), so they are doubled / shifted to act on the duty as the
# polish's do: beta 32 (moving) / 128 (holding) per unit residual = 16 / 64 per unit duty; std
# exp(-3.2) = 0.041 residual = 0.082 duty. Written before its start's validation result; it runs
# only if that start beats v1_dagger_anchor_ppo on both suite means of the family validation set
# (0.513 / 391), and goes to TEST only if it then beats the shipped polish there on both
# (0.521 / 372) with all 8 family means better on both than every controller (the rule in
# v1_dagger_h16_l1_feat300_ramp_big_rff_it12_ppo_anchor_fw8.yaml). Run:
#   python -m agents.train --config configs/agents/v1_dagger_rff_polish.yaml
name: v1_dagger_rff_polish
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
init_from: runs/v1_dagger_h16_l1_feat300_ramp_big_rff_it12_ppo_anchor_fw8__opening_weight=0.25_s100/model.zip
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
      opening_weight: 4.0  # the polish's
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
