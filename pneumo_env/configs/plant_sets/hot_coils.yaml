# Plant set "hot_coils": both coils hot: 80-120 °C, the end of Figure 5.3 (5.2: ~30 % acts like ~40 %).
# Ranges (low, high) drawn uniformly per episode on top of the env's base plant; see
# pneumo_env.randomization.RandomizationConfig for every field. This file is the definition.
randomization:
  supply_coil_temperature_c: [80.0, 120.0]
  exhaust_coil_temperature_c: [80.0, 120.0]
  infeasible: redraw
