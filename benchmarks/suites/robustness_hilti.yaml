# The paper's Table "Initialization and robustness ablation" on six simulated sequences with the Hilti
# rig, two per environment type: ground floor (the floor_EG tour, at rest for 6 s first, and the same
# tour starting with a full turn in place), upper floors (the replays of the real floor_1-2025-05-05 and
# floor_2-2025-10-28 trajectories), underground (the floor_UG1 tour, at rest first and turning first).
# 3 seeds, the first 30 s of each (the initialization's part; a 30 s clip renders in about 4 minutes),
# the full pipeline against the reduced one (standard initialization, no merging), and the full one
# without the seeding's band corners (on the Hilti rig it then never seeds). The fault injection
# (a loss the reduced pipeline does not recover from) is on the built-in site: benchmarks/suites/robustness.yaml.
# Needs ../shared/data.
#   build/bin/mvp_slam ablate --suite benchmarks/suites/robustness_hilti.yaml --out build/ablate-robustness-hilti
description: initialization and robustness, full vs reduced, on six sequences with the Hilti rig (first 30 s)
scenarios:
  - tour_floor_EG
  - tour_floor_EG_turning
  - floor_1-2025-05-05
  - floor_2-2025-10-28
  - tour_floor_UG1
  - tour_floor_UG1_turning
seeds: [1, 2, 3]
duration_s: 30.0
configs:
  - ../../configs/full.yaml
  - ../../configs/ablations/reduced_init.yaml
  - ../../configs/ablations/no_band_corners.yaml
