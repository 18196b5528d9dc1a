# The full pipeline told that init_pose.tum may be off by 0.5 m and 5 deg (1 sigma), for issue 11's
# robustness case (the demo_init_error scenario): the first keyframe is held at the initial pose only that
# firmly (Steps 1 and 2), a first correction on an axis spreads from the start and may turn the map by up
# to 3 sigmas, and the association's gate starts wider, as if 15 m had been walked (1 + 0.1 x 15 = 2.5 m).
# Before the first correction the heading alignment turns the map by what the confirmed walls measure
# against the plan's directions (on by default with initial_pose_sigma; docs/plan-integration.md).
description: MVP-SLAM with an initial pose known to within 0.5 m and 5 deg
base: ../full.yaml
modules:
  - name: plan
    params:
      initial_pose_sigma: {xy_m: 0.5, yaw_deg: 5.0}
      association: {initial_length_m: 15.0}
