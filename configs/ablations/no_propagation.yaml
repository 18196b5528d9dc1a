# Ablation: Step 2 off. The mini-graph's targets are written back to their keyframes alone (later
# keyframes follow the newest one), without the propagation graph and its earlier-correction priors.
description: full pipeline, Step 1 targets written back without propagation
base: ../full.yaml
modules:
  - name: plan
    params: {propagate: false}
