# Ablation: the full pipeline with the standard five-point two-view initialization only (no gyro-aided
# strategy); inertial map merging stays on. Isolates what the gyro-aided initialization brings.
description: full pipeline with the standard two-view initialization only
base: ../full.yaml
modules:
  - name: slam
    params:
      slam:
        initializer: {strategies: [two_view]}
