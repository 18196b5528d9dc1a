# Ablation: Step 3 off. Corrected keyframes carry no plan prior into later inertial BAs.
description: full pipeline without persistent plan priors in local BA
base: ../full.yaml
modules:
  - name: slam
    params:
      slam:
        local_ba: {plan_priors: false}
