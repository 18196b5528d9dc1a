# Local mapping's ORB-SLAM3 steps, each turned off: fusion of duplicated points, the inertial-only scale
# refinement and keyframe culling, on the replays and the floor_UG1 tour (the vio_replays datasets).
#   python3 scripts/vio_benchmark.py --suite benchmarks/suites/vio_mapping_ablation.yaml \
#     --out benchmarks/results/vio_mapping_ablation --deterministic
description: VIO local-mapping ablation (fusion, scale refinement, keyframe culling) on the replays and the floor_UG1 tour
scenarios:
  - floor_1-2025-05-05
  - floor_2-2025-05-05
  - floor_2-2025-10-28
  - tour_floor_UG1
seeds: [1]
configs:
  - ../../configs/vio.yaml
  - ../../configs/ablations/vio_no_fusion.yaml
  - ../../configs/ablations/vio_no_scale_refinement.yaml
  - ../../configs/ablations/vio_no_culling.yaml
