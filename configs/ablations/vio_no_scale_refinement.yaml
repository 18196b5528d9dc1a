# The visual-inertial SLAM whose two IMU refinements (5 s and 15 s after the initialization) are the full
# inertial BA alone, without ORB-SLAM3's inertial-only scale and gravity MAP before it.
base: ../vio.yaml
modules:
  - name: slam
    params:
      slam:
        refine_scale: false
