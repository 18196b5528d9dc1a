# The labels of fused points: the shipped module carries them over to the point kept (labels.carry_over_fused),
# beside the module that loses them with the merged point's id (as before), on one SLAM map:
#   python3 scripts/walls_benchmark.py --deterministic --ablation configs/ablations/walls_fused_labels.yaml
description: visual-inertial SLAM with the wall module with and without the fused points' labels
base: ../walls.yaml
modules:
  - name: walls_fused_labels_lost   # a fused point's labels are lost with its id
    type: wall_detection
    params:
      segmenter: {type: dataset_labels}
      file: walls_fused_labels_lost.json
      labels: {carry_over_fused: false}
