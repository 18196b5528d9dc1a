# Ablation: MVP-SLAM without loop closing (configs/full.yaml before it existed): revisits are not
# recognized, only the plan corrects drift.
description: full pipeline without loop closing
base: ../full.yaml
modules:
  - name: slam
    params:
      slam:
        loop_closing: {enabled: false}
