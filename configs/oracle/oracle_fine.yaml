# The lookahead oracle (baselines/oracle.py) as the teacher of configs/agents/v1_dagger_h8_l1_feat300_fine.yaml:
# 0.01-duty candidates in 0.15-0.40, where the valves start to open and the default 0.05 grid is
# coarse, and half the default opening weight. Privileged (it plans on the true plant); evaluate it
# with `pneumo-env evaluate --policies oracle:configs/oracle/oracle_fine.yaml ...`.
fine_band: [0.15, 0.40, 0.01]
opening_weight: 0.01
plant_version: v1  # the plant it was measured on (the oracle itself plans on whatever plant it drives)
