# The 2026-12-23 changes to the wall fit and the crossing test, one variant per module on one SLAM map:
# closed gaps bridged only to enough points beyond them (fit.min_points_past_closed_gap) and crossings
# counted from 10 deg instead of 20 (crossing.min_angle_deg), against the module before them and a few
# neighbours. Every variant sets both keys, so the file means the same whatever the defaults.
#   python3 scripts/walls_benchmark.py --deterministic --seeds 1,2,3 \
#       --ablation configs/ablations/walls_bridge_tail.yaml --out benchmarks/results/walls_bridge_tail
description: visual-inertial SLAM with the wall module and the bridge-tail and crossing-angle variants
base: ../walls.yaml
modules:
  - name: walls_before   # as before 2026-12-23: every closed gap bridged, crossings counted from 20 deg
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_before.json
      fit: {min_points_past_closed_gap: 1}
      crossing: {min_angle_deg: 20}
  - name: walls_cross10   # crossings counted from 10 deg
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_cross10.json
      fit: {min_points_past_closed_gap: 1}
      crossing: {min_angle_deg: 10}
  - name: walls_tail3   # closed gaps bridged to at least 3 points beyond
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_tail3.json
      fit: {min_points_past_closed_gap: 3}
      crossing: {min_angle_deg: 20}
  - name: walls_tail5   # ... to at least 5
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_tail5.json
      fit: {min_points_past_closed_gap: 5}
      crossing: {min_angle_deg: 20}
  - name: walls_tail8   # ... to at least 8
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_tail8.json
      fit: {min_points_past_closed_gap: 8}
      crossing: {min_angle_deg: 20}
  - name: walls_both3   # 10 deg and 3 points: the shipped defaults
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_both3.json
      fit: {min_points_past_closed_gap: 3}
      crossing: {min_angle_deg: 10}
  - name: walls_both5   # 10 deg and 5 points
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_both5.json
      fit: {min_points_past_closed_gap: 5}
      crossing: {min_angle_deg: 10}
  - name: walls_gap09   # closed gaps only up to 0.9 m (a door is wider)
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_gap09.json
      fit: {min_points_past_closed_gap: 1, max_closed_gap_m: 0.9}
      crossing: {min_angle_deg: 20}
  - name: walls_door05   # tracked walls split at 0.5 m doorways
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_door05.json
      fit: {min_points_past_closed_gap: 1}
      crossing: {min_angle_deg: 20}
      occlusion: {door_min_m: 0.5}
  - name: walls_more   # 24 walls and 20 rejections per keyframe
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_more.json
      fit: {min_points_past_closed_gap: 1, max_walls: 24, max_rejections: 20}
      crossing: {min_angle_deg: 20}
  - name: walls_more_both3   # 24 walls, 20 rejections, 10 deg, 3 points
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_more_both3.json
      fit: {min_points_past_closed_gap: 3, max_walls: 24, max_rejections: 20}
      crossing: {min_angle_deg: 10}
