# The wall module's parameters, one change at a time beside the shipped module (walls.json), all on the
# same SLAM map: the sweep behind the values in docs/parameters.md. Scored like walls_filters.yaml:
#   python3 scripts/walls_benchmark.py --ablation configs/ablations/walls_parameters.yaml
description: visual-inertial SLAM with the wall module and one-parameter variants side by side
base: ../walls.yaml
modules:
  - name: walls_threshold_8cm   # MSAC threshold 8 cm instead of 5
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_threshold_8cm.json
      fit: {inlier_threshold_m: 0.08}
  - name: walls_gap_1m   # segments split at gaps over 1 m instead of 0.6
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_gap_1m.json
      fit: {max_gap_m: 1.0}
  - name: walls_min_inliers_20   # a wall segment needs 20 points instead of 12
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_min_inliers_20.json
      fit: {min_inliers: 20}
  - name: walls_confirm_2   # confirmed after 2 keyframes' fits instead of 3
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_confirm_2.json
      track: {confirm_fits: 2}
  - name: walls_withhold_2   # new points withheld for 2 labelled observations instead of 3
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_withhold_2.json
      labels: {withhold_observations: 2}
  - name: walls_margin_1   # the label flips at +-1 instead of +-2
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_margin_1.json
      labels: {flip_margin: 1}
  - name: walls_depth_12m   # depth band up to 12 m instead of 8
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_depth_12m.json
      labels: {depth_max_m: 12.0}
  - name: walls_label_5hz   # labels from a third of the tracked frames (5 Hz)
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_label_5hz.json
      label_rate_hz: 5
