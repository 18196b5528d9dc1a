# Visual-inertial SLAM on the demo scenario rendered on the fly by the `simulator` source (run without
# --dataset); the simulated dataset files are written to <run>/simulated/ for eval and plot.
description: visual-inertial SLAM on the demo scenario, simulated on the fly
base: vio.yaml
modules:
  - name: source
    type: simulator
    params:
      scenario: scenarios/demo.yaml
