# Feedforward duty at the verge of moving the piston (thesis 6.6.1):
# f(y) = c0 + c1*y + c2*y^2 per valve. Written by scripts/identify_feedforward.py
supply_feedforward:
- 0.19395
- 0.08021
- -0.00346
exhaust_feedforward:
- 0.28572
- -0.05522
- -0.00282
resistance_slope_supply: 0.19732
resistance_slope_exhaust: 0.25076
identification:
  plant: nominal PlantParams()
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
  - 0.19727
  - 0.20117
  - 0.20508
  - 0.21094
  - 0.21484
  - 0.21875
  - 0.22266
  - 0.22656
  - 0.22852
  - 0.23242
  - 0.23633
  - 0.24023
  - 0.24414
  - 0.24805
  - 0.25195
  - 0.25586
  - 0.25977
  - 0.26367
  - 0.26758
  exhaust_duty:
  - 0.2832
  - 0.2793
  - 0.27734
  - 0.27539
  - 0.27148
  - 0.26953
  - 0.26562
  - 0.26367
  - 0.25977
  - 0.25781
  - 0.25391
  - 0.25195
  - 0.24805
  - 0.24609
  - 0.24219
  - 0.24023
  - 0.23633
  - 0.23438
  - 0.23047
