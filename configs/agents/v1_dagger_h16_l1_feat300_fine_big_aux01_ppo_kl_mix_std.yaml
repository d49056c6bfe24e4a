# v1_dagger_h16_l1_feat300_fine_big_ppo_kl_mix_std.yaml from the student trained with the auxiliary
# parameter head (configs/agents/v1_dagger_h16_l1_feat300_fine_big_aux01.yaml, aux_parameter_weight 0.1;
# validation 0.481 / 530 against the plain student's 0.489 / 515); everything else the same.
# v1_dagger_h8_l1_feat300_fine_big_ppo_kl_mix_std.yaml from the 256x256 student with 16 past periods
# (configs/agents/v1_dagger_h16_l1_feat300_fine_big.yaml); the env's history is 16 to match; everything else the same.
# v1_dagger_h8_l1_feat300_fine_ppo_kl_mix_std.yaml from the larger (256x256, 12-iteration) student of the fine-band
# oracle (configs/agents/v1_dagger_h8_l1_feat300_fine_big.yaml); everything else the same.
# v1_dagger_h8_l1_feat300_fine_ppo_kl_mix.yaml exploring with std 0.082 (log-std -2.5) instead of the
# student's 0.22 (-1.5): from the fine-band student PPO lost accuracy on validation (0.561, 0.576
# against the student's 0.526; a third of the step size: 0.610) while cutting openings. PPO optimises
# the policy with its exploration noise, and near the valves' opening duties a noise of 0.22 duty
# makes the mean move away from them.
# v1_dagger_h8_l1_feat300_ppo_kl_mix.yaml from the student of the fine-band oracle
# (configs/agents/v1_dagger_h8_l1_feat300_fine.yaml); everything else the same.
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
name: v1_dagger_h16_l1_feat300_fine_big_aux01_ppo_kl_mix_std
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
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2.0
n_envs: 8
total_timesteps: 1500000
seed: 100
init_from: runs/v1_dagger_h16_l1_feat300_fine_big_aux01/model.zip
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
  net_arch: [256, 256]
  log_std_init: -1.5
out_dir: runs
progress_bar: false
