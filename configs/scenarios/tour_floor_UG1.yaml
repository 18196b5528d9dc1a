# A generated tour through the real plan floor_UG1.png with the real rig calibration.
# Needs the ../shared/data folder of the development setup.
description: generated 120 s tour on floor_UG1.png
floorplan: ../../../shared/data/hilti2026/floorplans/masks_with_windows/floor_UG1.png
trajectory:
  tour: {waypoints: 12, outline_gap_m: 8.0}   # the level is open to the outside by a 6 m vehicle ramp
rig:
  calibration: ../../../shared/data/hilti2026/calibration/kalibr_imucam_chain.yaml
building: {ceiling_height_m: 3.4}
duration_s: 120.0
seed: 1
as_built: {props_per_100m2: 3.0, clutter_per_100m2: 1.5}   # a parking level: props and columns, few walls
