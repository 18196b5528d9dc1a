# Splitting tracked walls at the doorways their sight lines show (occlusion.split_at_doors), against not
# splitting and against shorter or longer doorways, each beside the shipped module on one SLAM map:
#   python3 scripts/walls_benchmark.py --deterministic --ablation configs/ablations/walls_doorways.yaml \
#       --out benchmarks/results/walls_doorways
description: visual-inertial SLAM with the wall module and doorway-splitting variants side by side
base: ../walls.yaml
modules:
  - name: walls_no_door_split   # a wall's extent runs through the doors in it (the earlier module)
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_no_door_split.json
      occlusion: {split_at_doors: false}
  - name: walls_door_1m   # doorways of at least 1 m
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_door_1m.json
      occlusion: {door_min_m: 1.0}
  - name: walls_door_3_open   # doorways holding 3 open stretches
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_door_3_open.json
      occlusion: {door_min_open: 3}
