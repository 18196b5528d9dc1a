# Ablation: MVP-SLAM without the floor plan (the SLAM task's baseline): walls are still detected, nothing
# is associated or corrected.
description: full pipeline without the plan integration
base: ../full.yaml
modules:
  - name: plan
    enabled: false
