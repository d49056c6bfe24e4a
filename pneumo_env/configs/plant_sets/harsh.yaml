# Plant set "harsh": everything at once, towards the hard end: hot coils, diodes, spread, low supply, high friction, sensor noise.
# Ranges (low, high) drawn uniformly per episode on top of the env's base plant; see
# pneumo_env.randomization.RandomizationConfig for every field. This file is the definition.
randomization:
  supply_coil_temperature_c: [60.0, 120.0]
  exhaust_coil_temperature_c: [60.0, 120.0]
  supply_diode_probability: 1.0
  exhaust_diode_probability: 1.0
  discharge_coefficient_spread: 0.1
  spring_preload_spread: 0.1
  coil_resistance_spread: 0.1
  supply_pressure_pa: [7.0e+5, 7.5e+5]
  friction_scale: [1.0, 1.5]
  sensor_noise_std: [0.002, 0.005]
  infeasible: redraw
