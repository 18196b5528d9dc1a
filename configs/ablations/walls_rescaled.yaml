# Ablation: the wall module scales its walls (world geometry and keyframe-frame measurements) with the
# map when an IMU refinement rescales it, so the first plan correction, which waits for the last
# refinement, takes the walls seen before it at the new scale (semantics/wall_detection_module.cpp,
# docs/walls.md).
description: full pipeline, walls rescaled with the map at the IMU refinements
base: ../full.yaml
modules:
  - name: walls
    params:
      rescale_with_map: true
