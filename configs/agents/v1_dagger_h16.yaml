# Issue "Agents that generalise": DAgger from the lookahead oracle (agents/imitate.py), with a
# longer observed history than v1_dagger.yaml (16 past positions and actions instead of 4:
# the oracle acts on the chamber pressures and the piston velocity, which the student can only
# infer from the past) and two more iterations.
# The student observes the measured position, reference, error, the coil resistances and
# the history; the oracle plans on the true plant state and parameters. Data on the
# suite's TRAIN split only: a mixture of all eight reference families (TRAIN member seeds) on
# the "default" plant set, env seeds 40000-40015. iterations: 1 is plain behaviour cloning.
name: v1_dagger_h16
env_id: PneumoActuatorRandomized-v1
env_kwargs:
  reference: {type: family_mixture}
  episode_steps: 1500
  max_episode_steps: 1500
  history: 16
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
policy_kwargs:
  net_arch: [128, 128]
  log_std_init: -1.5
value_warmup_steps: 2000
gamma: 0.98
out_dir: runs
