"""The optional thermal model of thesis 5.3 (Figure 5.5)."""

import numpy as np

from pneumo_env.params import PlantParams
from pneumo_env.physics import layout as L
from pneumo_env.plant import Plant, rest_state


def test_pressure_recovers_after_exhaust_pulse_while_piston_stays_stuck():
    """Figure 5.5: after an exhaust pulse the gas, cooled by the expansion, warms up again
    from the walls; the pressure rises with both valves shut while static friction holds
    the piston. Tolerances: the gas cools by at least 0.3 K in the pulse, the pressure then
    rises by at least 5 mbar in 0.36 s, and the piston does not move at all."""
    params = PlantParams(thermal_model=True)
    plant = Plant(params)
    plant.reset(rest_state(params, 0.02))
    plant.step(0.0, 0.3)  # a first pulse takes the pressure through the friction band
    for _ in range(20):
        plant.step(0.0, 0.0)
    t_before = plant.state[L.T_GAS]
    plant.step(0.0, 0.3)  # the exhaust pulse that moves the piston
    plant.step(0.0, 0.0)
    x_after, p_after, t_after = plant.piston_position_m, plant.pressure_pa, plant.state[L.T_GAS]
    assert x_after < 0.02  # the pulse moved the piston ...
    assert t_after < t_before - 0.3  # ... and cooled the gas
    pressures = []
    for _ in range(18):
        plant.step(0.0, 0.0)
        pressures.append(plant.pressure_pa)
        assert plant.piston_position_m == x_after  # stuck, to the bit
    assert pressures[-1] - p_after >= 500.0
    assert np.all(np.diff(pressures) > 0.0)  # monotone recovery
    assert plant.state[L.T_GAS] > t_after


def test_isothermal_default_keeps_pressure_constant_between_pulses():
    """Without the option (2.27) holds: a shut, held cylinder keeps its pressure exactly."""
    params = PlantParams()
    plant = Plant(params)
    plant.reset(rest_state(params, 0.02))
    plant.step(0.0, 0.3)
    for _ in range(3):
        plant.step(0.0, 0.0)
    p0 = plant.pressure_pa
    for _ in range(18):
        plant.step(0.0, 0.0)
    assert plant.pressure_pa == p0
    assert plant.state[L.T_GAS] == params.air_temperature_k
