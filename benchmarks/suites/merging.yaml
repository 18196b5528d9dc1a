# Map merging after a tracking loss (issue 10): the inertial merge (IMU dead reckoning across the loss)
# and the merge through place recognition (a verified revisit of the lost map), each alone and both, on
# the demo tour with the lights out for 4 s (demo_dark) and the tour back to its start with the same
# dark interval (demo_loop_dark), 3 seeds. The visual-inertial SLAM alone (no plan), so what the merges
# do is not mixed with the plan corrections.
#   build/bin/mvp_slam ablate --suite benchmarks/suites/merging.yaml --out build/ablate-merging
description: map merging after a tracking loss, inertial vs place recognition, on the demo tours with a dark interval
scenarios:
  - demo_dark
  - demo_loop_dark
seeds: [1, 2, 3]
configs:
  - ../../configs/vio.yaml
  - ../../configs/ablations/vio_place_merge_only.yaml
  - ../../configs/ablations/vio_no_merging.yaml
