# The demo site and tour, short and at a low resolution: cheap enough to render for every smoke batch.
base: ../../../configs/scenarios/demo.yaml
rig:
  # Relative paths resolve beside this file, not beside the base: the demo's rig is named again.
  calibration: ../../../configs/scenarios/demo_rig/imucam.yaml
  imu: ../../../configs/scenarios/demo_rig/imu.yaml
  resolution_scale: 0.1   # 147 x 144
  camera_rate_hz: 10.0
