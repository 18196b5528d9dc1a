# Ablation: the paper's order of the initialization strategies as far as they are built: the gyro-aided
# two-view first, the standard five-point one when it fails (configs/full.yaml has the gyro-aided one
# alone). Inertial map merging stays on.
description: full pipeline with the gyro-aided, then the standard two-view initialization
base: ../full.yaml
modules:
  - name: slam
    params:
      slam:
        initializer: {strategies: [gyro_two_view, two_view]}
