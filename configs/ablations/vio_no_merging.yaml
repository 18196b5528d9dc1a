# The visual-inertial SLAM without map merging of either kind: a map started after a tracking loss stays
# in its own frame, and the frames of the map given up lose their poses.
base: ../vio.yaml
modules:
  - name: slam
    params:
      slam:
        merge_maps: false
        loop_closing: {merge_maps: false}
