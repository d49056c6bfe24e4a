# Evaluated (not tuned) resistance_feedforward on nominal plant v1 (PneumoDrivingCase-v1),
# on the references under tuning.references (split recorded per reference):
# python scripts/tune_baselines.py resistance_feedforward --start baselines/configs/gain_scheduled.yaml --samples 0 --refine 0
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
resistance_slope_supply: 0.32682
resistance_slope_exhaust: 0.38848
tuning:
  command: python scripts/tune_baselines.py resistance_feedforward --start baselines/configs/gain_scheduled.yaml
    --samples 0 --refine 0
  script: scripts/tune_baselines.py
  plant_version: v1
  env_id: PneumoDrivingCase-v1
  seed: 0
  samples: 0
  refine: 0
  slope_grid: null
  start: baselines/configs/gain_scheduled.yaml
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
  objective: 0.54858
  mean_rel_error_pct: 0.3279
  openings_per_s: 4.41346
  per_reference:
    driving_thesis:10000:600:
      mean_rel_error_pct: 0.1371
      openings: 556
    driving_smooth:10000:600:
      mean_rel_error_pct: 0.28942
      openings: 2266
    step_ladder:10000:60:
      mean_rel_error_pct: 0.39558
      openings: 60
    slow_ramps:10000:60:
      mean_rel_error_pct: 0.29542
      openings: 233
    sine:10000:60:
      mean_rel_error_pct: 0.41572
      openings: 734
    chirp:10000:60:
      mean_rel_error_pct: 1.3905
      openings: 2291
    random_walk:10000:60:
      mean_rel_error_pct: 0.50827
      openings: 708
    end_stop_holds:10000:60:
      mean_rel_error_pct: 1.2548
      openings: 37
