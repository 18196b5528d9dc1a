# The visual-inertial SLAM tracking every frame (30 Hz on the Hilti sequences) instead of at most 15 Hz.
base: ../vio.yaml
modules:
  - name: slam
    params:
      tracking_rate_hz: 0
