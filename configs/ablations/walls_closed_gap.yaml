# The closed-gap bridging (fit.max_closed_gap_m: gaps of 0.6-1.2 m in a fit's points are bridged unless a
# sight line of the last 5 keyframes passes through them) and the crossing test, each changed beside the
# shipped module, on one SLAM map:
#   python3 scripts/walls_benchmark.py --deterministic --ablation configs/ablations/walls_closed_gap.yaml
description: visual-inertial SLAM with the wall module and closed-gap / crossing variants side by side
base: ../walls.yaml
modules:
  - name: walls_no_closed_gap   # every gap over 0.6 m splits (the fit before the closed gaps)
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_no_closed_gap.json
      fit: {max_closed_gap_m: 0.6}
  - name: walls_no_crossing   # walls that cross a better-supported one stay
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_no_crossing.json
      crossing: {enabled: false}
  - name: walls_no_closed_gap_no_crossing   # both off: the module before either
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_no_closed_gap_no_crossing.json
      fit: {max_closed_gap_m: 0.6}
      crossing: {enabled: false}
  - name: walls_gap_1_2m   # every gap up to 1.2 m bridged, doors too
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_gap_1_2m.json
      fit: {max_gap_m: 1.2}
  - name: walls_closed_gap_1_5m   # closed gaps up to 1.5 m
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_closed_gap_1_5m.json
      fit: {max_closed_gap_m: 1.5}
  - name: walls_closed_gap_window_1   # only the fitting keyframe's sight lines judge a gap
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_closed_gap_window_1.json
      occlusion: {gap_window_keyframes: 1}
  - name: walls_closed_gap_two_lines   # a gap is open when two lines pass through it
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_closed_gap_two_lines.json
      occlusion: {min_through_gap: 2}
