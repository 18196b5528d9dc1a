# The visual-inertial SLAM with semantic wall detection (paper Sec. III-C): walls fitted to the map
# points labelled wall, tracked across keyframes and written to walls.json (in the plan frame when the
# dataset has init_pose.tum). No floor plan enters the estimate (configs/full.yaml adds it).
description: visual-inertial SLAM with wall detection (no floor plan)
base: vio.yaml
modules:
  - name: slam
    params:
      # Keyframe views list the points of every keyframe within 10 m (the wall fit's radius), so a wall
      # mapped on an earlier pass adds its points to this one's fit.
      slam: {map_view_radius_m: 10.0}
  - name: walls
    type: wall_detection
    params:
      # The dataset's label images (the simulator's); `type: onnx` runs a model instead (segmentation.md).
      segmenter: {type: dataset_labels}
      file: walls.json
      label_rate_hz: 0   # every tracked frame
      # Fits cut where the keyframes' images say they leave their plane (a door, a corner), and walls
      # trimmed where their stretches end in open space or in no evidence at all (docs/walls.md).
      photometric: {enabled: true}
      occlusion: {trim_open_ends: true, trim_min_open: 0}
