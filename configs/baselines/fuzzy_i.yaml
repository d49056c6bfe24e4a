# Tuned fuzzy_i on nominal plant v1 (PneumoDrivingCase-v1),
# on the references under tuning.references (split recorded per reference):
# python scripts/tune_baselines.py fuzzy_i --samples 100 --refine 30 --seed 0
plant_version: v1
e_zero: 0.009714194884164374
e_medium:
- 0.0046837095348464235
- 0.023108255829493368
- 0.06666205007999661
e_big:
- 0.02144083261494361
- 0.12354510585562423
y_big:
- 0.32330776256555416
- 0.914720832839331
u_zero: 15.008539141533275
u_medium:
- 20.69059631754999
- 31.449253765471774
- 43.82030359327161
u_big:
- 15.293983246092917
- 83.08445251216625
exhaust_output_scale: 1.159640342115679
e_range: 0.06
map_errors: 25
map_positions: 11
integral:
  tolerance: 0.0026230081967370707
  outer_limit: 0.08293803267714707
  gain_supply: 25.248598110054164
  gain_exhaust: 27.625843680655276
tuning:
  command: python scripts/tune_baselines.py fuzzy_i --samples 100 --refine 30 --seed 0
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
  objective: 0.62963
  mean_rel_error_pct: 0.38678
  openings_per_s: 4.85705
  per_reference:
    driving_thesis:10000:600:
      mean_rel_error_pct: 0.13918
      openings: 800
    driving_smooth:10000:600:
      mean_rel_error_pct: 0.3049
      openings: 2714
    step_ladder:10000:60:
      mean_rel_error_pct: 0.32914
      openings: 129
    slow_ramps:10000:60:
      mean_rel_error_pct: 0.43355
      openings: 393
    sine:10000:60:
      mean_rel_error_pct: 0.76538
      openings: 798
    chirp:10000:60:
      mean_rel_error_pct: 1.28233
      openings: 1847
    random_walk:10000:60:
      mean_rel_error_pct: 0.99131
      openings: 697
    end_stop_holds:10000:60:
      mean_rel_error_pct: 1.81367
      openings: 199
