# Ablation (paper's "reduced" initialization and robustness configuration): MVP-SLAM as a standard
# visual-inertial SLAM initializes and recovers: the standard five-point two-view initialization only,
# and a map given up after a tracking loss is not merged with the next one, neither by the IMU nor by
# place recognition (its frames lose their poses, and the new map is outside the plan frame).
description: full pipeline with the standard initialization and without map merging
base: ../full.yaml
modules:
  - name: slam
    params:
      slam:
        merge_maps: false
        initializer: {strategies: [two_view]}
        loop_closing: {merge_maps: false}
