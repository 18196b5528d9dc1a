# The SLAM task of the visual-inertial front end (issue 8's numbers): the three replays of real Hilti
# trajectories and the floor_UG1 tour at the default resolution: as shipped, cam0 alone, every frame. Needs
# ../shared/data; renders about 17 000 image pairs on a first run (an hour on 2 cores), then reuses them.
#   build/bin/mvp_slam ablate --suite benchmarks/suites/vio_replays.yaml --out build/ablate-vio --workers 1
# ablate runs every configuration deterministic (pipeline.threads 0); one worker keeps its real-time
# factor that of one core. The shipped, threaded speed is measured by scripts/run_benchmarks.sh vio.
description: VIO on the three replays and the floor_UG1 tour (SLAM task, no plan)
scenarios:
  - floor_1-2025-05-05
  - floor_2-2025-05-05
  - floor_2-2025-10-28
  - tour_floor_UG1
seeds: [1]
configs:
  - ../../configs/vio.yaml
  - ../../configs/ablations/vio_cam0_only.yaml
  - ../../configs/ablations/vio_every_frame.yaml
