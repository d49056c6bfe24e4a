# gain_scheduled.yaml (tuned on the nominal plant, where R/R_0 = 1 and the correction
# vanishes) plus the resistance slopes g_v identified by scripts/identify_feedforward.py
# (feedforward_nominal.yaml). Not tuned separately.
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
resistance_slope_supply: 0.19732
resistance_slope_exhaust: 0.25076
