# Initialization and robustness (the paper's Table "Initialization and robustness ablation", issue 10), on
# the built-in site only so far: the demo tour (at rest for 6 s first), the same tour starting with a full
# turn in place (configs/scenarios/demo_turning.yaml) and with the lights out for 4 s
# (configs/scenarios/demo_dark.yaml: the track is lost for good and a second map starts), 3 seeds, the
# full pipeline (cross-camera seeding, then the gyro-aided initialization; inertial map merging) against
# the reduced one (standard initialization, no merging), the full one without the seeding, with the
# standard initialization alone, and with seeding, gyro-aided then standard (the paper's order).
#   build/bin/mvp_slam ablate --suite benchmarks/suites/robustness.yaml --out build/ablate-robustness
# About 15 minutes on 2 cores once the nine 30 s scenarios are rendered (45 runs).
description: initialization and robustness, full vs reduced, on the demo tour with and without a dark interval
scenarios:
  - demo
  - demo_turning
  - demo_dark
seeds: [1, 2, 3]
configs:
  - ../../configs/full.yaml
  - ../../configs/ablations/no_seeding.yaml
  - ../../configs/ablations/reduced_init.yaml
  - ../../configs/ablations/standard_two_view.yaml
  - ../../configs/ablations/gyro_then_standard.yaml
