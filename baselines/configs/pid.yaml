# Tuned pid on the nominal plant: python scripts/tune_baselines.py pid --samples 0 --refine 30 --seed 1 --start the result of --samples 100 --seed 0
gain_supply: 11.62473
gain_exhaust: 7.97428
derivative_time_supply_s: 0.01816
derivative_time_exhaust_s: 0.00867
deadband: 0.00542
integral:
  tolerance: 0.00376
  outer_limit: 0.09781
  gain_supply: 24.22036
  gain_exhaust: 31.47605
tuning:
  script: scripts/tune_baselines.py
  seed: 1
  samples: 0
  refine: 30
  start: "the result of --samples 100 --seed 0"
  opening_weight: 0.05
  reference: synthesize_driving_case(seed=1), first 600 s
  objective: 0.24383
  mean_rel_error_pct: 0.18233
  openings_per_s: 1.23
