# Replay of the real reference trajectory of floor_1_2025-05-05_run_1 (LiDAR ground truth, cam0 in the plan frame)
# through a synthetic site built from the real plan, with the real rig calibration.
# Needs the ../shared/data folder of the development setup.
description: replay of floor_1_2025-05-05_run_1 on floor_1.png (real plan, real motion, real calibration, synthetic appearance)
floorplan: ../../../shared/data/hilti2026/floorplans/masks_with_windows/floor_1.png
trajectory:
  tum: ../../../shared/data/hilti2026/groundtruth/floor_1_2025-05-05_run_1.txt
rig:
  calibration: ../../../shared/data/hilti2026/calibration/kalibr_imucam_chain.yaml
seed: 1
