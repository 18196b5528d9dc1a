# IMU strapdown dead reckoning from the dataset's initial pose: the no-vision baseline.
description: IMU-only dead reckoning baseline (no vision, no bias estimation)
pipeline:
  threads: 0            # 0 = deterministic single thread; N > 0 = one worker thread per module
modules:
  - name: source
    type: asl_source
    params:
      decode_images: false   # dead reckoning needs only the image stamps
  - name: dead_reckoning
    type: imu_dead_reckoning
    params:
      anchor: auto           # init_pose.tum when the dataset has one, else gravity-levelled at frame 0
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
