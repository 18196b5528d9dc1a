# The visual-inertial SLAM with semantic wall detection (paper Sec. III-C): walls fitted to the map
# points labelled wall, tracked across keyframes and written to walls.json (in the plan frame when the
# dataset has init_pose.tum). No floor plan enters the estimate (configs/full.yaml adds it).
description: visual-inertial SLAM with wall detection (no floor plan)
base: vio.yaml
modules:
  - name: walls
    type: wall_detection
    params:
      # The dataset's label images (the simulator's); `type: onnx` runs a model instead (segmentation.md).
      segmenter: {type: dataset_labels}
      file: walls.json
      label_rate_hz: 0   # every tracked frame
