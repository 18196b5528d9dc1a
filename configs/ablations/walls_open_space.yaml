# How much open space rejects a tracked wall (occlusion.min_open_m: open stretches shorter than this never
# reject, a door), each beside the shipped module (1 m) on one SLAM map:
#   python3 scripts/walls_benchmark.py --ablation configs/ablations/walls_open_space.yaml \
#       --out benchmarks/results/walls_open_space
description: visual-inertial SLAM with the wall module and open-space variants side by side
base: ../walls.yaml
modules:
  - name: walls_open_0_75m   # three open stretches reject
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_open_0_75m.json
      occlusion: {min_open_m: 0.75}
  - name: walls_open_0_5m   # two open stretches reject
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_open_0_5m.json
      occlusion: {min_open_m: 0.5}
  - name: walls_open_1_5m   # six open stretches reject
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_open_1_5m.json
      occlusion: {min_open_m: 1.5}
