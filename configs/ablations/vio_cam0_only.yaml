# The visual-inertial SLAM on cam0 alone: what the second (back-to-back) fisheye brings.
base: ../vio.yaml
modules:
  - name: slam
    params:
      slam:
        cameras: [0]
