# Tuned p_feedforward on the nominal plant: python scripts/tune_baselines.py p_feedforward --samples 80 --seed 0 --duration 600
supply_feedforward:
- 0.194
- 0.0802
- -0.0035
exhaust_feedforward:
- 0.2857
- -0.0552
- -0.0028
feedforward_scale: 0.99384
gain_supply: 0.65192
gain_exhaust: 7.70053
deadband: 0.00459
tuning:
  script: scripts/tune_baselines.py
  seed: 0
  samples: 80
  opening_weight: 0.05
  reference: synthesize_driving_case(seed=1), first 600 s
  objective: 0.19441
  mean_rel_error_pct: 0.12724
  openings_per_s: 1.34333
