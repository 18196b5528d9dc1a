# Ablation: Step 3's persistent plan priors softer across the wall in later inertial BAs, s = 1e3
# (sigma ~3 cm, near the interior faces' as-built tolerance of 4 cm that Step 1 already uses) instead of
# the paper's 1e4 (1 cm). Stiff, a prior keeps what the correction believed across the wall, also when a
# loop closure later says otherwise (floor_1 seed 3: the estimate drifted 0.3 m in 8 s after its loop,
# its interior walls' priors outside the loop's essential graph). Measured on the suite, not adopted
# (docs/plan-integration.md).
description: full pipeline with softer persistent plan priors in local BA (s = 1e3)
base: ../full.yaml
modules:
  - name: slam
    params:
      slam:
        local_ba: {plan_prior: {s: 1000}}
