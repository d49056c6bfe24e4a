# configs/oracle/oracle_fine.yaml planning for a ramp (reference_model "ramp": the reference
# extrapolated at the rate of its last two changes, a step held) over a short horizon of
# 3 periods (60 ms) with opening weight 0.03: the one-pulse-then-coast plan cannot follow a
# moving reference for 8 periods. Privileged (true plant); measured on non-TEST seeds first.
fine_band: [0.15, 0.40, 0.01]
opening_weight: 0.03
horizon: 3
reference_model: ramp
plant_version: v1  # the plant it was measured on (the oracle itself plans on whatever plant it drives)
