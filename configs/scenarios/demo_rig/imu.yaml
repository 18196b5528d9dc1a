%YAML:1.0
# IMU noise of the repository's demo rig (Kalibr convention, SI units): a MEMS IMU of the BMI085 class,
# with the densities inflated about 2x over the datasheet as is usual for VIO.
imu0:
  T_i_b:
    - [1.0, 0.0, 0.0, 0.0]
    - [0.0, 1.0, 0.0, 0.0]
    - [0.0, 0.0, 1.0, 0.0]
    - [0.0, 0.0, 0.0, 1.0]
  accelerometer_noise_density: 2.5e-3
  accelerometer_random_walk: 1.0e-3
  gyroscope_noise_density: 5.0e-4
  gyroscope_random_walk: 3.0e-4
  model: kalibr
  rostopic: /imu/data_raw
  time_offset: 0.0
  update_rate: 1000
