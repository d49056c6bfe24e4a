# Plant set "default": the domain randomisation of the ...Randomized-v0/-v1 IDs and of training.
# This file IS the definition (pneumo_env.plant_sets reads it; nothing restates it in code).
# Ranges are (low, high), drawn uniformly once per episode; omit a key (or null) to keep nominal.
randomization:
  supply_coil_temperature_c: [-20.0, 120.0]   # °C, coil temperature -> resistance (5.1)
  exhaust_coil_temperature_c: [-20.0, 120.0]  # °C
  supply_diode_probability: 0.5               # free-wheel diode present ("diode") else "clamp"
  exhaust_diode_probability: 0.5
  discharge_coefficient_spread: 0.1           # ±10 % part-to-part, each valve
  spring_preload_spread: 0.1                  # ±10 %
  coil_resistance_spread: 0.1                 # ±10 % on R_0
  supply_pressure_pa: [7.0e+5, 8.5e+5]        # Pa absolute (nominal 8.2e5)
  friction_scale: [0.5, 1.5]                  # factor on static, Coulomb and viscous friction
  sensor_noise_std: [0.0, 0.005]              # fraction of stroke
  infeasible: redraw                          # draw again if the plant cannot reach the stroke
                                              # range (pneumo_env.feasibility); or "report"
