# Floor-plan integration on the built-in site (issue 11): the full pipeline against the same pipeline
# without the plan, on the demo tour, the tour starting with a turn in place and the tour with the lights
# out for 4 s (a second map, merged back by dead reckoning), 3 seeds each. Needs no external data.
#   build/bin/mvp_slam ablate --suite benchmarks/suites/plan_sim.yaml --out build/ablate-plan-sim
# About 9 minutes on 2 cores once the nine 30 s scenarios are rendered (18 runs).
description: floor-plan integration on the built-in site, with and without the plan
scenarios:
  - demo
  - demo_turning
  - demo_dark
seeds: [1, 2, 3]
configs:
  - ../../configs/full.yaml
  - ../../configs/ablations/no_plan.yaml
