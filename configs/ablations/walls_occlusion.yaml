# The occlusion check across keyframes (docs/walls.md, "Occlusion"): the tracked walls that the sight
# lines of the keyframes around their re-fits pass through along most of their extent, beside the shipped
# module (walls.json), on one SLAM map per scenario:
#   python3 scripts/walls_benchmark.py --deterministic --ablation configs/ablations/walls_occlusion.yaml \
#       --out benchmarks/results/walls_occlusion
description: visual-inertial SLAM with the wall module and variants of the occlusion check across keyframes
base: ../walls.yaml
modules:
  - name: walls_no_occlusion_across_keyframes   # the per-fit check only (the earlier module)
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_no_occlusion_across_keyframes.json
      occlusion: {across_keyframes: false}
  - name: walls_tally_every_keyframe   # every later keyframe tallies, however far the wall's pass
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_tally_every_keyframe.json
      occlusion: {tally_window_keyframes: 1000000}
  - name: walls_open_fraction_30_percent
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_open_fraction_30_percent.json
      occlusion: {max_open_fraction: 0.3}
  - name: walls_open_fraction_70_percent
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_open_fraction_70_percent.json
      occlusion: {max_open_fraction: 0.7}
  - name: walls_lines_through_20_percent   # counting lines instead of stretches
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_lines_through_20_percent.json
      occlusion: {max_open_fraction: 1.0, max_through_fraction: 0.2}
  - name: walls_lines_through_20_percent_and_stretches   # either test
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_lines_through_20_percent_and_stretches.json
      occlusion: {max_through_fraction: 0.2}
  - name: walls_threshold_8cm   # more recall, more false walls: does the check take them out?
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_threshold_8cm.json
      fit: {inlier_threshold_m: 0.08}
  - name: walls_threshold_8cm_no_occlusion_across_keyframes
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_threshold_8cm_no_occlusion_across_keyframes.json
      fit: {inlier_threshold_m: 0.08}
      occlusion: {across_keyframes: false}
