# Tuned fuzzy_i on the nominal plant: python scripts/tune_baselines.py fuzzy_i --samples 0 --refine 30 --seed 2 --start the --samples 100 --seed 0 result (e_range 0.06)
e_zero: 0.0132
e_medium:
- 0.00504
- 0.04869
- 0.06792
e_big:
- 0.03415
- 0.10241
y_big:
- 0.28694
- 0.93582
u_zero: 9.15805
u_medium:
- 12.21538
- 18.08145
- 33.85
u_big:
- 17.48364
- 58.73007
exhaust_output_scale: 1.51603
e_range: 0.06
map_errors: 25
map_positions: 11
integral:
  tolerance: 0.00288
  outer_limit: 0.12556
  gain_supply: 9.74888
  gain_exhaust: 8.57409
tuning:
  script: scripts/tune_baselines.py
  seed: 2
  samples: 0
  refine: 30
  slope_grid: null
  start: "the --samples 100 --seed 0 result (e_range 0.06)"
  opening_weight: 0.05
  reference: synthesize_driving_case(seed=1), first 600 s
  objective: 0.24805
  mean_rel_error_pct: 0.1783
  openings_per_s: 1.395
