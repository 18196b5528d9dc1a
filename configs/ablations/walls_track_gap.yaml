# The tracker's extent gap (how far apart along the wall a re-fit may lie from a known wall's extent and
# still be that wall, extending it) beside the shipped module, on one SLAM map:
#   python3 scripts/walls_benchmark.py --deterministic --ablation configs/ablations/walls_track_gap.yaml
description: visual-inertial SLAM with the wall module and tracker extent-gap variants side by side
base: ../walls.yaml
modules:
  - name: walls_track_gap_0_6m   # re-fits within 0.6 m (the fitter's segment gap) instead of 1 m
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_track_gap_0_6m.json
      track: {extent_gap_m: 0.6}
  - name: walls_track_gap_0_3m   # re-fits within 0.3 m
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_track_gap_0_3m.json
      track: {extent_gap_m: 0.3}
  - name: walls_track_gap_0   # re-fits must touch or overlap the extent
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_track_gap_0.json
      track: {extent_gap_m: 0.0}
