# Ablation: the paper's full order of the initialization strategies: the cross-camera metric seeding,
# the gyro-aided two-view when it fails, the standard five-point one last (configs/full.yaml stops
# after the gyro-aided one). Inertial map merging stays on.
description: full pipeline with seeding, then the gyro-aided, then the standard two-view initialization
base: ../full.yaml
modules:
  - name: slam
    params:
      slam:
        initializer: {strategies: [cross_camera_seed, gyro_two_view, two_view]}
