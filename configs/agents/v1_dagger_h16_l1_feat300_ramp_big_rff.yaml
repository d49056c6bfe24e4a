# v1_dagger_h16_l1_feat300_ramp_big.yaml (the 256x256 16-period student of the ramp oracle, the
# start of the shipped v1_dagger_anchor_ppo / v1_dagger_polish_ppo) as a *residual* student of
# the resistance feedforward (ImitationConfig.residual, agents/residual.py BatchedResidual): it
# observes the env's observation with the feedforward's duty appended and outputs the
# correction a, u = clip(u_rff + 2 a, -1, 1) (scale 2: every oracle duty is representable; the
# label is (u_oracle - u_rff) / 2). Half the DAgger iterations of the plain student (6, 288 k
# samples; that one took 64 min), to fit in one session.
#
# Question, written before the run (docs/agents.md "A residual student of the resistance
# feedforward"): on TEST the front agents lose most cells on error to the resistance
# feedforward, the controller tuned on the nominal bench plant, most on `nominal`. Does a
# student that is handed that controller's duty (its knowledge of the nominal plant, and of the
# coil resistance) track more accurately on the near-nominal sets than the plain student?
# Measured on the family validation set only (seeds 9000-9004 x all 8 plant sets x every
# family, 3000 steps; `docs/validation_families/student_rff`), against the plain student's
# 0.485 % / 479 openings per min there (nominal 0.463 / 477; the feedforward 0.438 / 455).
# Rule, fixed before the run: the anchored PPO stage (the fw8 recipe with this residual) runs
# only if this student is better than the plain student on both suite means of that set;
# nothing of it goes to TEST unless a PPO stage from it beats the shipped v1_dagger_polish_ppo
# on both suite means of the family validation set (0.521 / 372) with all 8 family means
# better on both than every controller. TEST seeds (1000-1999) are not used to choose.
name: v1_dagger_h16_l1_feat300_ramp_big_rff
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
iterations: 6
steps_per_iteration: 3000
beta_decay: 0.5
epochs: 15
batch_size: 512
learning_rate: 0.001
loss: l1
features: {error_gain: 300.0, velocity_gain: 300.0}  # agents/features.py
residual: {base: resistance_feedforward, scale: 2.0}  # agents/residual.py
policy_kwargs:
  net_arch: [256, 256]
  log_std_init: -1.5
value_warmup_steps: 2000
gamma: 0.98
out_dir: runs
