# The segment gap and its neighbours beside the shipped module, on one SLAM map:
#   python3 scripts/walls_benchmark.py --deterministic --ablation configs/ablations/walls_gap.yaml
description: visual-inertial SLAM with the wall module and segment-gap variants side by side
base: ../walls.yaml
modules:
  - name: walls_gap_0_8m   # segments split at gaps over 0.8 m instead of 0.6
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_gap_0_8m.json
      fit: {max_gap_m: 0.8}
  - name: walls_gap_1m   # segments split at gaps over 1 m instead of 0.6
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_gap_1m.json
      fit: {max_gap_m: 1.0}
  - name: walls_gap_1_2m   # segments split at gaps over 1.2 m instead of 0.6
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_gap_1_2m.json
      fit: {max_gap_m: 1.2}
  - name: walls_gap_1_5m   # segments split at gaps over 1.5 m instead of 0.6
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_gap_1_5m.json
      fit: {max_gap_m: 1.5}
  - name: walls_gap_1m_threshold_6cm   # gaps over 1 m, MSAC threshold 6 cm
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_gap_1m_threshold_6cm.json
      fit: {max_gap_m: 1.0, inlier_threshold_m: 0.06}
  - name: walls_gap_1m_min_inliers_15   # gaps over 1 m, 15 points per segment
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_gap_1m_min_inliers_15.json
      fit: {max_gap_m: 1.0, min_inliers: 15}
  - name: walls_gap_1m_confirm_4   # gaps over 1 m, confirmed after 4 keyframes' fits
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_gap_1m_confirm_4.json
      fit: {max_gap_m: 1.0}
      track: {confirm_fits: 4}
  - name: walls_gap_1m_confirm_2   # gaps over 1 m, confirmed after 2 keyframes' fits
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_gap_1m_confirm_2.json
      fit: {max_gap_m: 1.0}
      track: {confirm_fits: 2}
