%YAML:1.0
# The repository's own rig for scenarios that must run without ../shared (the demo): two back-to-back
# ~200 degree Kannala-Brandt fisheyes on a 1 kHz IMU, with the geometry of a consumer 360 camera
# (optical axes along -y and +y of the IMU, 4 cm baseline, sensors mounted upside down). Values are
# representative, not a calibration of a real unit. Masks are computed from the model (no mask files).
cam0:
  T_cam_imu:
    - [0.0, 0.0, -1.0, 0.020]
    - [1.0, 0.0, 0.0, 0.015]
    - [0.0, -1.0, 0.0, -0.012]
    - [0.0, 0.0, 0.0, 1.0]
  cam_overlaps: []
  camera_model: pinhole
  distortion_coeffs: [0.03, -0.015, 0.002, -0.0004]
  distortion_model: equidistant
  intrinsics: [465.0, 463.0, 735.5, 719.5]
  resolution: [1472, 1440]
  rostopic: /cam0/image_raw
  timeshift_cam_imu: -0.0065

cam1:
  T_cam_imu:
    - [0.0, 0.0, 1.0, -0.020]
    - [1.0, 0.0, 0.0, 0.015]
    - [0.0, 1.0, 0.0, -0.028]
    - [0.0, 0.0, 0.0, 1.0]
  cam_overlaps: []
  camera_model: pinhole
  distortion_coeffs: [0.04, -0.035, 0.009, -0.0012]
  distortion_model: equidistant
  intrinsics: [478.0, 476.0, 736.5, 720.5]
  resolution: [1472, 1440]
  rostopic: /cam1/image_raw
  timeshift_cam_imu: -0.0065
