# The demo: about 30 s walking through the procedural site, with the repository's own rig.
# Needs nothing outside the repository (make demo).
description: 30 s tour through the generated construction site (no external data)
floorplan:
  generate: {seed: 7, width_m: 30.0, depth_m: 20.0}
trajectory:
  # Standing still past the anchoring time (init_pose.tum, 5 s): an anchored run starts at rest.
  tour: {waypoints: 6, standing_s: 6.0, turn_in_place_every_s: 40.0}
rig:
  calibration: demo_rig/imucam.yaml
  imu: demo_rig/imu.yaml
  resolution_scale: 0.35   # 515 x 504: rendered in about a minute on 2 cores (the default is 0.5)
  camera_rate_hz: 15.0
duration_s: 30.0
seed: 7
