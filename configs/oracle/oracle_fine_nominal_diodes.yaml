# DIAGNOSTIC: configs/oracle/oracle_fine.yaml planning on each episode's true parameters except
# the "diodes" group, which it takes at the env's base (nominal) value (OracleConfig.plan_on:
# nominal_diodes; groups in baselines/oracle.py GROUPS), the true state still: what knowing that one
# group is worth to the planner. oracle_fine_nominal.yaml takes every group at its base value.
fine_band: [0.15, 0.40, 0.01]
opening_weight: 0.01
plan_on: nominal_diodes
plant_version: v1
