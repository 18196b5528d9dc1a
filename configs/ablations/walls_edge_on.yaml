# The segment size and the two edge-on tests of the wall fit (docs/walls.md, "Edge-on lines"), beside the
# shipped module (walls.json), all on one SLAM map per scenario; every variant spells out all four values:
#   python3 scripts/walls_benchmark.py --deterministic --ablation configs/ablations/walls_edge_on.yaml \
#       --out benchmarks/results/walls_edge_on
description: visual-inertial SLAM with the wall module and variants of the segment size and edge-on tests
base: ../walls.yaml
modules:
  - name: walls_20_points_no_edge_tests   # the earlier operating point (full.yaml keeps it)
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_20_points_no_edge_tests.json
      fit: {min_inliers: 20, inlier_threshold_m: 0.05, max_view_angle_deg: 90, max_incidence_deg: 90}
  - name: walls_20_points
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_20_points.json
      fit: {min_inliers: 20, inlier_threshold_m: 0.05, max_view_angle_deg: 60, max_incidence_deg: 75}
  - name: walls_no_edge_tests
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_no_edge_tests.json
      fit: {min_inliers: 12, inlier_threshold_m: 0.05, max_view_angle_deg: 90, max_incidence_deg: 90}
  - name: walls_no_view_angle
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_no_view_angle.json
      fit: {min_inliers: 12, inlier_threshold_m: 0.05, max_view_angle_deg: 90, max_incidence_deg: 75}
  - name: walls_no_incidence
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_no_incidence.json
      fit: {min_inliers: 12, inlier_threshold_m: 0.05, max_view_angle_deg: 60, max_incidence_deg: 90}
  - name: walls_threshold_8cm
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_threshold_8cm.json
      fit: {min_inliers: 12, inlier_threshold_m: 0.08, max_view_angle_deg: 60, max_incidence_deg: 75}
