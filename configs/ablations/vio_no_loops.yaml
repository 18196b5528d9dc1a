# The visual-inertial SLAM without loop closing: drift between visits of a place stays in the map
# (configs/vio.yaml before loop closing existed).
base: ../vio.yaml
modules:
  - name: slam
    params:
      slam:
        loop_closing: {enabled: false}
