# Wall detection (issue 9's numbers): the three replays of real Hilti trajectories and the floor_UG1 tour
# at the default resolution, the same datasets as vio_replays.yaml. Needs ../shared/data to render them.
#   python3 scripts/walls_benchmark.py
# `config` gives the precision/recall and the wall module's share of the run time (threaded, as shipped);
# `ablation` runs every variant beside the shipped module on one map per scenario.
description: wall detection on the three replays and the floor_UG1 tour
scenarios:
  - floor_1-2025-05-05
  - floor_2-2025-05-05
  - floor_2-2025-10-28
  - tour_floor_UG1
config: ../../configs/walls.yaml
ablation: ../../configs/ablations/walls_filters.yaml
