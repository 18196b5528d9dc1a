# Ablation: the association gate fixed at d0 (no growth with the distance travelled since the last
# exterior match, no drift-saturated distance).
description: full pipeline with a fixed association gate
base: ../full.yaml
modules:
  - name: plan
    params:
      association: {gate_alpha: 0.0, l_min_m: 1.0e6, l_max_m: 1.0e6}
