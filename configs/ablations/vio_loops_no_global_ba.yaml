# Loop closing without the full inertial BA after the essential graph: the loop's drift spread along
# the path by the essential graph's sigmas alone.
base: ../vio.yaml
modules:
  - name: slam
    params:
      slam:
        loop_closing: {global_ba: false}
