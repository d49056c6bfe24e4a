# Tuned gain_scheduled on nominal plant v1 (PneumoDrivingCase-v1),
# on the references under tuning.references (split recorded per reference):
# python scripts/tune_baselines.py gain_scheduled --start baselines/configs/p_feedforward.yaml --samples 0 --slope-grid -1.0 -0.5 0.0 0.5 1.0 --refine 30 --seed 1
plant_version: v1
supply_feedforward:
- 0.21277
- 0.1185
- 0.00403
exhaust_feedforward:
- 0.34593
- -0.10669
- 0.00403
feedforward_scale: 0.9188619957608251
gain_supply: 4.587837953504416
gain_exhaust: 9.677589767448668
deadband: 0.0049356228955992
gain_slope_supply: 1.0
gain_slope_exhaust: 0.0
tuning:
  command: python scripts/tune_baselines.py gain_scheduled --start baselines/configs/p_feedforward.yaml
    --samples 0 --slope-grid -1.0 -0.5 0.0 0.5 1.0 --refine 30 --seed 1
  script: scripts/tune_baselines.py
  plant_version: v1
  env_id: PneumoDrivingCase-v1
  seed: 1
  samples: 0
  refine: 30
  slope_grid:
  - -1.0
  - -0.5
  - 0.0
  - 0.5
  - 1.0
  start: baselines/configs/p_feedforward.yaml
  identified: baselines/configs/feedforward_nominal.yaml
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
  objective: 0.51853
  mean_rel_error_pct: 0.296
  openings_per_s: 4.45064
  per_reference:
    driving_thesis:10000:600:
      mean_rel_error_pct: 0.13289
      openings: 509
    driving_smooth:10000:600:
      mean_rel_error_pct: 0.21404
      openings: 2301
    step_ladder:10000:60:
      mean_rel_error_pct: 0.36463
      openings: 59
    slow_ramps:10000:60:
      mean_rel_error_pct: 0.29865
      openings: 286
    sine:10000:60:
      mean_rel_error_pct: 0.41919
      openings: 750
    chirp:10000:60:
      mean_rel_error_pct: 1.39563
      openings: 2287
    random_walk:10000:60:
      mean_rel_error_pct: 0.50529
      openings: 714
    end_stop_holds:10000:60:
      mean_rel_error_pct: 1.24326
      openings: 37
