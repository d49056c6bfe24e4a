# Tuned pid on nominal plant v1 (PneumoDrivingCase-v1),
# on the references under tuning.references (split recorded per reference):
# python scripts/tune_baselines.py pid --samples 100 --refine 30 --seed 0
plant_version: v1
gain_supply: 11.155826264540359
gain_exhaust: 12.998130054558212
derivative_time_supply_s: 0.018690941674312223
derivative_time_exhaust_s: 0.013203741691391416
deadband: 0.004774233187377564
integral:
  tolerance: 0.004006421755023097
  outer_limit: 0.06327544613434836
  gain_supply: 18.760589531268575
  gain_exhaust: 36.091297542923606
tuning:
  command: python scripts/tune_baselines.py pid --samples 100 --refine 30 --seed 0
  script: scripts/tune_baselines.py
  plant_version: v1
  env_id: PneumoDrivingCase-v1
  seed: 0
  samples: 100
  refine: 30
  slope_grid: null
  start: defaults
  identified: null
  opening_weight: 0.05
  references:
  - family: driving_thesis
    seed: 10000
    split: train
    duration_s: 600.0
  - family: driving_smooth
    seed: 10000
    split: train
    duration_s: 600.0
  - family: step_ladder
    seed: 10000
    split: train
    duration_s: 60.0
  - family: slow_ramps
    seed: 10000
    split: train
    duration_s: 60.0
  - family: sine
    seed: 10000
    split: train
    duration_s: 60.0
  - family: chirp
    seed: 10000
    split: train
    duration_s: 60.0
  - family: random_walk
    seed: 10000
    split: train
    duration_s: 60.0
  - family: end_stop_holds
    seed: 10000
    split: train
    duration_s: 60.0
  objective: 0.71385
  mean_rel_error_pct: 0.49529
  openings_per_s: 4.37115
  per_reference:
    driving_thesis:10000:600:
      mean_rel_error_pct: 0.17572
      openings: 640
    driving_smooth:10000:600:
      mean_rel_error_pct: 0.44041
      openings: 2384
    step_ladder:10000:60:
      mean_rel_error_pct: 0.40356
      openings: 134
    slow_ramps:10000:60:
      mean_rel_error_pct: 0.68867
      openings: 462
    sine:10000:60:
      mean_rel_error_pct: 1.21299
      openings: 821
    chirp:10000:60:
      mean_rel_error_pct: 1.73438
      openings: 1546
    random_walk:10000:60:
      mean_rel_error_pct: 1.39401
      openings: 755
    end_stop_holds:10000:60:
      mean_rel_error_pct: 1.28265
      openings: 77
