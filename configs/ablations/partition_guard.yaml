# The full pipeline refusing a wall that lies nearer an opposed plan face up to 0.5 m behind its best
# face: seen from the best face's side, a surface where the partition's far face is means the near face
# was not built where drawn (a side not boarded yet), and the match would pull the map across the
# partition's thickness (floor_1 seed 1, face 383). Off in full.yaml until the whole suite on every seed
# decides it: on the simulator's as-built walls it costs recall (docs/plan-integration.md).
description: MVP-SLAM with walls at a partition's far face refused
base: ../full.yaml
modules:
  - name: plan
    params:
      association: {max_partition_m: 0.5}
