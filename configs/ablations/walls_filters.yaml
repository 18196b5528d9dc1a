# The wall detection ablation in one run: the shipped wall module (walls.json) and one variant per
# module below, each writing its own file, all following the same SLAM map, so the variants differ only in
# what they switch off. Each variant is the shipped module (its photometric check and trim of ends as in
# walls.yaml) with one part switched. Score each with `mvp_slam eval --walls RUN/walls_<variant>.json`;
# scripts/walls_benchmark.py runs and pools them over the suite.
description: visual-inertial SLAM with the wall module and its ablation variants side by side
base: ../walls.yaml
modules:
  - name: walls_no_hysteresis   # the last label decides (no saturating counter)
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_no_hysteresis.json
      photometric: {enabled: true}
      occlusion: {trim_open_ends: true, trim_min_open: 0}
      labels: {hysteresis: false}
  - name: walls_no_gravity_filter   # wall labels kept on points seen from above or below
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_no_gravity_filter.json
      photometric: {enabled: true}
      occlusion: {trim_open_ends: true, trim_min_open: 0}
      labels: {gravity_filter: false}
  - name: walls_no_depth_band   # labels used at any depth
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_no_depth_band.json
      photometric: {enabled: true}
      occlusion: {trim_open_ends: true, trim_min_open: 0}
      labels: {depth_band: false}
  - name: walls_withholding   # new points no wall points until 3 labelled observations (off as shipped)
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_withholding.json
      photometric: {enabled: true}
      occlusion: {trim_open_ends: true, trim_min_open: 0}
      labels: {withholding: true}
  - name: walls_no_filters   # all label filters off (withholding is as shipped)
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_no_filters.json
      photometric: {enabled: true}
      occlusion: {trim_open_ends: true, trim_min_open: 0}
      labels: {hysteresis: false, gravity_filter: false, depth_band: false, withholding: false}
  - name: walls_no_contiguity   # every plane inlier is the wall, whatever its gaps
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_no_contiguity.json
      photometric: {enabled: true}
      occlusion: {trim_open_ends: true, trim_min_open: 0}
      fit: {contiguity_check: false}
  - name: walls_no_occlusion   # fits the keyframe sees through are kept
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_no_occlusion.json
      photometric: {enabled: true}
      occlusion: {enabled: false}
  - name: walls_label_7hz   # labels from every other tracked frame (7.5 Hz): half the label cost
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_label_7hz.json
      photometric: {enabled: true}
      occlusion: {trim_open_ends: true, trim_min_open: 0}
      label_rate_hz: 7.5
  - name: walls_bridge_to_any   # a closed gap bridged even to one point beyond it (as before 2026-12-23)
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_bridge_to_any.json
      photometric: {enabled: true}
      occlusion: {trim_open_ends: true, trim_min_open: 0}
      fit: {min_points_past_closed_gap: 1}
  - name: walls_crossing_20deg   # only crossings 20 deg apart or more count as an X (as before 2026-12-23)
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_crossing_20deg.json
      photometric: {enabled: true}
      occlusion: {trim_open_ends: true, trim_min_open: 0}
      crossing: {min_angle_deg: 20}
