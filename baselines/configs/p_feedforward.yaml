# Tuned p_feedforward on nominal plant v1 (PneumoDrivingCase-v1),
# on the references under tuning.references (split recorded per reference):
# python scripts/tune_baselines.py p_feedforward --samples 100 --refine 30 --seed 0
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
tuning:
  command: python scripts/tune_baselines.py p_feedforward --samples 100 --refine 30 --seed 0
  script: scripts/tune_baselines.py
  plant_version: v1
  env_id: PneumoDrivingCase-v1
  seed: 0
  samples: 100
  refine: 30
  slope_grid: null
  start: defaults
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
  objective: 0.55458
  mean_rel_error_pct: 0.32747
  openings_per_s: 4.54231
  per_reference:
    driving_thesis:10000:600:
      mean_rel_error_pct: 0.12863
      openings: 545
    driving_smooth:10000:600:
      mean_rel_error_pct: 0.27224
      openings: 2255
    step_ladder:10000:60:
      mean_rel_error_pct: 0.41797
      openings: 58
    slow_ramps:10000:60:
      mean_rel_error_pct: 0.32754
      openings: 280
    sine:10000:60:
      mean_rel_error_pct: 0.40218
      openings: 723
    chirp:10000:60:
      mean_rel_error_pct: 1.55083
      openings: 2381
    random_walk:10000:60:
      mean_rel_error_pct: 0.57282
      openings: 798
    end_stop_holds:10000:60:
      mean_rel_error_pct: 1.23415
      openings: 46
