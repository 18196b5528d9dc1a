# A second, smaller procedural site with a shorter tour, at the smoke suite's low resolution.
base: ../../../configs/scenarios/demo.yaml
floorplan:
  generate: {seed: 11, width_m: 20.0, depth_m: 14.0}
trajectory:
  tour: {waypoints: 4, standing_s: 3.0, speed_mps: 0.8}
rig:
  calibration: ../../../configs/scenarios/demo_rig/imucam.yaml
  imu: ../../../configs/scenarios/demo_rig/imu.yaml
  resolution_scale: 0.1
  camera_rate_hz: 10.0
