# configs/oracle/oracle_fine.yaml with opening weight 0.08 instead of 0.01: a more openings-averse
# planner, to see whether any oracle reaches PID's openings on fast sines and chirps with less
# error than every controller (docs/agents.md, "The goal, plainly"). Measured on non-TEST seeds only.
fine_band: [0.15, 0.40, 0.01]
opening_weight: 0.08
plant_version: v1  # the plant it was measured on (the oracle itself plans on whatever plant it drives)
