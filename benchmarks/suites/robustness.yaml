# Initialization and robustness (the paper's Table "Initialization and robustness ablation", issue 10), on
# the built-in site only so far: the demo tour and the same tour with the lights out for 4 s
# (configs/scenarios/demo_dark.yaml: the track is lost for good and a second map starts), 3 seeds, the
# full pipeline against the reduced one (standard initialization, no inertial map merging) and against
# the full one with the standard initialization alone.
#   build/bin/mvp_slam ablate --suite benchmarks/suites/robustness.yaml --out build/ablate-robustness
# About 25 minutes on 2 cores (six 30 s renders, eighteen runs).
description: initialization and robustness, full vs reduced, on the demo tour with and without a dark interval
scenarios:
  - demo
  - demo_dark
seeds: [1, 2, 3]
configs:
  - ../../configs/full.yaml
  - ../../configs/ablations/reduced_init.yaml
  - ../../configs/ablations/standard_two_view.yaml
