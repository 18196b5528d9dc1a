# Dead reckoning without the plan's initial pose: anchored gravity-levelled at the first frame (origin at
# the IMU, yaw 0), so the trajectory is not in the plan frame. Shows what init_pose.tum is worth.
base: ../dead_reckoning.yaml
modules:
  - name: dead_reckoning
    params:
      anchor: gravity
