# Feedforward duty at the verge of moving the piston (thesis 6.6.1):
# f(y) = c0 + c1*y + c2*y^2 per valve, on plant_params('v1'). Written by
# python scripts/identify_feedforward.py --plant-version v1
plant_version: v1
supply_feedforward:
- 0.21277
- 0.1185
- 0.00403
exhaust_feedforward:
- 0.34593
- -0.10669
- 0.00403
resistance_slope_supply: 0.32682
resistance_slope_exhaust: 0.38848
identification:
  plant: plant_params('v1')
  settings:
    periods: 3
    settle_periods: 5
    move_threshold: 0.001
    tol: 0.0025
    degree: 2
  positions:
  - 0.05
  - 0.1
  - 0.15
  - 0.2
  - 0.25
  - 0.3
  - 0.35
  - 0.4
  - 0.45
  - 0.5
  - 0.55
  - 0.6
  - 0.65
  - 0.7
  - 0.75
  - 0.8
  - 0.85
  - 0.9
  - 0.95
  supply_duty:
  - 0.21875
  - 0.22461
  - 0.23047
  - 0.23633
  - 0.24219
  - 0.24805
  - 0.25586
  - 0.26172
  - 0.26758
  - 0.27344
  - 0.2793
  - 0.28516
  - 0.29102
  - 0.29688
  - 0.30273
  - 0.31055
  - 0.31641
  - 0.32227
  - 0.33008
  exhaust_duty:
  - 0.33984
  - 0.33594
  - 0.33008
  - 0.32422
  - 0.32031
  - 0.31445
  - 0.30859
  - 0.30469
  - 0.29883
  - 0.29297
  - 0.28906
  - 0.2832
  - 0.27734
  - 0.27344
  - 0.26758
  - 0.26367
  - 0.25781
  - 0.25391
  - 0.24805
