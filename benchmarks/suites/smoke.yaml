# The smallest ablation suite: two short simulated sequences x two seeds x the dead-reckoning baseline
# with and without the plan's initial pose. Later issues add their configurations and bigger suites.
#   build/bin/mvp_slam ablate --suite benchmarks/suites/smoke.yaml --out build/ablate-smoke
description: smoke test of the batch runner and the pipelines (about 25 s on 2 cores)
scenarios:
  - scenarios/smoke_demo.yaml
  - scenarios/smoke_small_site.yaml
duration_s: 12.0
seeds: [1, 2]
configs:
  - ../../configs/dead_reckoning.yaml
  - ../../configs/ablations/dead_reckoning_gravity_anchor.yaml
