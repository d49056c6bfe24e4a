# Plant set "nominal": the nominal plant, nothing randomised (cold coils at 27 °C, no diode: the thesis's bench, 5.7).
# Ranges (low, high) drawn uniformly per episode on top of the env's base plant; see
# pneumo_env.randomization.RandomizationConfig for every field. This file is the definition.
randomization: {}
