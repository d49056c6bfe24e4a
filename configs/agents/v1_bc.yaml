# Issue "Agents that generalise": plain behaviour cloning from the lookahead oracle
# (agents/imitate.py with one iteration: the oracle drives, the student is fitted once), with
# the same samples (16 envs x 18000 steps = 288,000) as v1_dagger's six iterations.
# The student observes exactly what v1_ppo_scratch observes (4 past positions and actions,
# the coil resistances); the oracle plans on the true plant state and parameters. Data on the
# suite's TRAIN split only: a mixture of all eight reference families (TRAIN member seeds) on
# the "default" plant set, env seeds 40000-40015. iterations: 1 is plain behaviour cloning.
name: v1_bc
env_id: PneumoActuatorRandomized-v1
env_kwargs:
  reference: {type: family_mixture}
  episode_steps: 1500
  max_episode_steps: 1500
  history: 4
  include_coil_resistance: true
  error_weight: 100.0
  opening_weight: 2.0
n_envs: 16
seed: 40000
oracle: {}
iterations: 1
steps_per_iteration: 18000
beta_decay: 0.5
epochs: 30
batch_size: 512
learning_rate: 0.001
policy_kwargs:
  net_arch: [128, 128]
  log_std_init: -1.5
value_warmup_steps: 0
gamma: 0.98
out_dir: runs
