# Plant set "diode": the free-wheel diode on both output stages (5.7: slow decay, valves stay open longer).
# Ranges (low, high) drawn uniformly per episode on top of the env's base plant; see
# pneumo_env.randomization.RandomizationConfig for every field. This file is the definition.
randomization:
  supply_diode_probability: 1.0
  exhaust_diode_probability: 1.0
  infeasible: redraw
