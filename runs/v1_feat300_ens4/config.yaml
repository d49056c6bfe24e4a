# Seed ensemble of 4 runs merged by python -m agents.ensemble: member 0's
# training config with the merged net_arch; the action is clip(mean of the members' action means, action bounds).
name: v1_feat300_ens4
algo: ppo
env_id: PneumoActuatorRandomized-v1
env_kwargs:
  reference:
    type: family_mixture
  randomization:
    mixture:
    - plant_set: default
      weight: 0.5
    - plant_set: harsh
      weight: 0.5
  episode_steps: 1500
  max_episode_steps: 1500
  history: 8
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 0.25
n_envs: 8
vec_env: native
asymmetric_critic: false
total_timesteps: 1500000
seed: 100
normalize_obs: false
eval_env_id: PneumoActuatorRandomized-v1
eval_env_kwargs:
  reference:
    type: family_mixture
  randomization:
    mixture:
    - plant_set: default
      weight: 0.5
    - plant_set: harsh
      weight: 0.5
  episode_steps: 1500
  max_episode_steps: 1500
  history: 8
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 0.25
eval_seeds:
- 20000
- 20001
- 20002
- 20003
- 20004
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
  target_kl: 0.02
policy_kwargs:
  net_arch:
    pi:
    - 512
    - 512
    vf:
    - 512
    - 512
  log_std_init: -1.5
out_dir: /work/main/runs
progress_bar: false
init_from: /work/main/runs/v1_dagger_h8_l1_feat300/model.zip
residual: null
_provenance:
  plant_version: v1
  package_version: 0.2.0
  git_revision: f12f8db0d22799ec6e5ccb908728af47bc71577a
  train_wall_s: 373.2
  num_timesteps: 1503232
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  numpy: 2.4.6
ensemble:
  members:
  - run: runs/v1_dagger_h8_l1_feat300_ppo_kl_mix__opening_weight=0.25_s100
    model_sha256: 585f7847465e7b491e95e18be369b671663c7a69c4e1d67ed0e7955a42b6c54e
  - run: runs/v1_dagger_h8_l1_feat300_ppo_kl_mix__opening_weight=0.25_s200
    model_sha256: 8f239524bcb8f8bcb953a5c34a540a756a0e913d553fc495acfa4742f1e11c86
  - run: runs/v1_dagger_h8_l1_feat300_ppo_kl_mix__opening_weight=0.25_s300
    model_sha256: 3894d96228af88db3dee9d4f4a49ee162279d1c07ac25cadb245eef5453ba5a8
  - run: runs/v1_dagger_h8_l1_feat300_ppo_kl_mix__opening_weight=0.25_s400
    model_sha256: 0a2c3dd50f35ed1c59aff44ede6688c5c93bd19a7121a135c2bbb93cb5055590
  combine: clip(mean of the members' action means, action bounds)
