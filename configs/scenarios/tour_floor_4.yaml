# A generated tour through the real plan floor_4.png with the real rig calibration.
# Needs the ../shared/data folder of the development setup.
description: generated 120 s tour on floor_4.png
floorplan: ../../../shared/data/hilti2026/floorplans/masks_with_windows/floor_4.png
trajectory:
  tour: {waypoints: 12}
rig:
  calibration: ../../../shared/data/hilti2026/calibration/kalibr_imucam_chain.yaml
building: {ceiling_height_m: 3.0}
duration_s: 120.0
seed: 1
