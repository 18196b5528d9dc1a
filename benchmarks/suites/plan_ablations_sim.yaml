# Issue 11's ablation overlays on the built-in site: each step of the plan integration, the anisotropic
# prior and the drift-aware gate switched off one at a time, beside the full pipeline and no plan, on the
# demo tour, the tour starting with a turn in place and the tour with the lights out (one seed each).
# Needs no external data.
#   build/bin/mvp_slam ablate --suite benchmarks/suites/plan_ablations_sim.yaml --out build/ablate-plan-ablations
description: plan-integration ablation overlays on the built-in site
scenarios:
  - demo
  - demo_turning
  - demo_dark
seeds: [1]
configs:
  - ../../configs/full.yaml
  - ../../configs/ablations/no_plan.yaml
  - ../../configs/ablations/no_propagation.yaml
  - ../../configs/ablations/no_persistence.yaml
  - ../../configs/ablations/isotropic_prior.yaml
  - ../../configs/ablations/no_drift_gate.yaml
