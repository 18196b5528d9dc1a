# The visual-inertial SLAM without ORB-SLAM3's culling of redundant keyframes: every keyframe stays in
# the map (and in every later full BA).
base: ../vio.yaml
modules:
  - name: slam
    params:
      slam:
        cull_keyframes: false
