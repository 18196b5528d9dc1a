# The visual-inertial SLAM without the inertial map merging: a map started after a tracking loss joins
# the one given up only where it revisits a place of it (map merging through place recognition).
base: ../vio.yaml
modules:
  - name: slam
    params:
      slam:
        merge_maps: false
