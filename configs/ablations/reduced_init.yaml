# Ablation (paper's "reduced" initialization and robustness configuration): MVP-SLAM as a standard
# visual-inertial SLAM initializes and recovers. A map given up after a tracking loss is not merged
# with the next one (its frames lose their poses, and the new map is outside the plan frame). The
# cross-camera seeding and gyro-aided initializers are not built yet, so `full` also initializes with
# the standard two-view initializer; only the map merging differs for now.
description: full pipeline without inertial map merging (the standard initialization and recovery)
base: ../full.yaml
modules:
  - name: slam
    params:
      slam:
        merge_maps: false
