# The visual-inertial SLAM without ORB-SLAM3's fusion of duplicated map points (local mapping then only
# triangulates and culls): what longer tracks across keyframes and cameras bring.
base: ../vio.yaml
modules:
  - name: slam
    params:
      slam:
        fuse_points: false
