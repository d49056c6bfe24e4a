# Plant set "cold_coils": both coils cold: -20 to 10 °C (winter start, 5.2: lower resistance, more force).
# Ranges (low, high) drawn uniformly per episode on top of the env's base plant; see
# pneumo_env.randomization.RandomizationConfig for every field. This file is the definition.
randomization:
  supply_coil_temperature_c: [-20.0, 10.0]
  exhaust_coil_temperature_c: [-20.0, 10.0]
  infeasible: redraw
