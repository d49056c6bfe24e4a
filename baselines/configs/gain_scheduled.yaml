# Tuned gain_scheduled on the nominal plant: python scripts/tune_baselines.py gain_scheduled --samples 0 --refine 0 --seed 1 --start baselines/configs/p_feedforward.yaml (slopes 0; itself refined by --refine 40 --seed 1: no gain) --slope-grid -1.0 -0.5 0.0 0.5 1.0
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
gain_slope_supply: 0.5
gain_slope_exhaust: 0.0
tuning:
  script: scripts/tune_baselines.py
  seed: 1
  samples: 0
  refine: 0
  slope_grid:
  - -1.0
  - -0.5
  - 0.0
  - 0.5
  - 1.0
  start: "baselines/configs/p_feedforward.yaml (slopes 0; a --refine 40 --seed 1 pass found no gain)"
  opening_weight: 0.05
  reference: synthesize_driving_case(seed=1), first 600 s
  objective: 0.19564
  mean_rel_error_pct: 0.12723
  openings_per_s: 1.36833
