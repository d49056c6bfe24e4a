# Plant set "spread": individual spread only (5.6): C_d, spring preload and R_0 of each valve ±10 %.
# Ranges (low, high) drawn uniformly per episode on top of the env's base plant; see
# pneumo_env.randomization.RandomizationConfig for every field. This file is the definition.
randomization:
  discharge_coefficient_spread: 0.1
  spring_preload_spread: 0.1
  coil_resistance_spread: 0.1
  infeasible: redraw
