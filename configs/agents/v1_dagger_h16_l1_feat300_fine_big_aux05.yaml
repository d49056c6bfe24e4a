# v1_dagger_h16_l1_feat300_fine_big.yaml with an auxiliary head that regresses the episode's 12
# randomised plant parameters from the actor's last hidden layer (aux_parameter_weight 0.5; agents/imitate.py
# ParameterHead): the diagnostics of docs/agents.md ("What the oracle knows that its students do not")
# found the student-oracle gap to be identifying the parameters, not the state. The head is a training
# signal only (privileged labels); the saved agent observes what the base recipe observes.
# v1_dagger_h8_l1_feat300_fine_big.yaml (256x256, 12 iterations, 15 epochs) with 16 past positions and actions
# (configs/agents/v1_dagger_h16_l1_feat300_fine.yaml): the two changes that each gave the most accurate
# fine-band students on validation, together.
# v1_dagger_h8_l1_feat300_fine.yaml with a larger student (256x256) and 12 DAgger iterations
# (576 k samples) and 15 epochs per iteration instead of 8 and 10: with the default oracle (and a
# default + harsh plant mix) that change gave the best student on
# validation (v1_dagger_h8_l1_mix_big, 0.606 / 306 against 0.646 / 302); here it asks whether the
# fine student's gap to its teacher (0.526 / 465 against 0.371 / 276) is one of capacity and data.
# v1_dagger_h8_l1_feat300.yaml with a more accurate teacher: the oracle with 0.01-duty candidates in
# 0.15-0.40 (where the valves start to open and the 0.05 grid is coarse) and half the opening weight.
# On the validation seeds (9000-9002, nominal/default/harsh, 60 s) that oracle has 0.371 % / 276 per
# min against the default oracle's 0.460 / 219, and on the nominal plant 0.315 / 307 against the
# resistance feedforward's 0.395 / 376 (docs/validation_features/oracle_fine/).
# v1_dagger_h8_l1_feat.yaml with 3x the gains (300): a 0.3 % error reads tanh(0.9) = 0.72 instead of
# 0.29, at the price of saturating at 1 % (the raw error stays in the observation).
# v1_dagger_h8_l1.yaml with magnified-error inputs in front of the student's MLP (agents/features.py):
# tanh(100 (r - y_k)) for the current and 8 past measurements and tanh(100 (y_k - y_k+1)) for their
# differences, so that the 0.1-1 % errors the oracle acts on are not 1e-3 of the input range.
# Issue "Agents that generalise": v1_dagger_h8.yaml with the student regressed by L1 (the conditional
# median of the oracle's duty) instead of MSE (its mean): the oracle's actions are 76 % exact zeros
# and pulses of 0.2-1 duty, and a mean over an ambiguous pulse/no-pulse state is a sub-threshold duty.
name: v1_dagger_h16_l1_feat300_fine_big_aux05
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
oracle: {fine_band: [0.15, 0.40, 0.01], opening_weight: 0.01}
iterations: 12
steps_per_iteration: 3000
beta_decay: 0.5
epochs: 15
batch_size: 512
learning_rate: 0.001
loss: l1
aux_parameter_weight: 0.5
features: {error_gain: 300.0, velocity_gain: 300.0}  # agents/features.py
policy_kwargs:
  net_arch: [256, 256]
  log_std_init: -1.5
value_warmup_steps: 2000
gamma: 0.98
out_dir: runs
