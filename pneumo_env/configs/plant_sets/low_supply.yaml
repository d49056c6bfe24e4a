# Plant set "low_supply": low supply pressure: 7.0-7.5 bar absolute instead of 8.2 (6.6.2: the feedforward depends on it).
# Ranges (low, high) drawn uniformly per episode on top of the env's base plant; see
# pneumo_env.randomization.RandomizationConfig for every field. This file is the definition.
randomization:
  supply_pressure_pa: [7.0e+5, 7.5e+5]
  infeasible: redraw
