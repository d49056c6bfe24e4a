# DIAGNOSTIC: configs/oracle/oracle_fine.yaml planning on the env's base (nominal) parameters
# instead of each episode's randomised ones, with the true state still (OracleConfig.plan_on).
# Its distance from oracle_fine.yaml is what knowing the plant's parameters (coil temperatures,
# diode, friction, spread, supply pressure, ...) is worth to the lookahead, apart from the state.
fine_band: [0.15, 0.40, 0.01]
opening_weight: 0.01
plan_on: nominal
plant_version: v1
