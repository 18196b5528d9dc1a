# IMU strapdown dead reckoning on the demo scenario rendered on the fly by the `simulator` source: no
# dataset folder (run it without --dataset). The simulated dataset files (calibration, plan, ground
# truth, initial pose) are written to <run>/simulated/ for eval and plot.
description: IMU-only dead reckoning on the demo scenario, simulated on the fly
pipeline:
  threads: 0
modules:
  - name: source
    type: simulator
    params:
      scenario: scenarios/demo.yaml   # relative to this file
      render_images: false            # dead reckoning needs only the image stamps
  - name: dead_reckoning
    type: imu_dead_reckoning
    params:
      anchor: auto
      camera: 0
      gravity: 9.81
      gyro_bias: [0.0, 0.0, 0.0]
      accel_bias: [0.0, 0.0, 0.0]
      initial_velocity: [0.0, 0.0, 0.0]
  - name: trajectory
    type: trajectory_sink
    params:
      file: trajectory.tum
      camera: 0
