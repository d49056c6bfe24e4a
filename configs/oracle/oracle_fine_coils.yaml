# DIAGNOSTIC: configs/oracle/oracle_fine.yaml planning on the env's base (nominal) parameters with
# each episode's true coil temperatures and coil R_0 (OracleConfig.plan_on: coils), the true state
# still: what the ECU's coil-resistance measurement (thesis 5.2) could give a model-based planner.
# Between oracle_fine_nominal.yaml (nothing known) and oracle_fine.yaml (everything known).
fine_band: [0.15, 0.40, 0.01]
opening_weight: 0.01
plan_on: coils
plant_version: v1
