# The demo tour with init_pose.tum off the truth by 0.5 m (in a random direction) and 5 deg (either way),
# drawn per seed: issue 11's robustness case, in which later plan corrections must absorb the error
# (configs/ablations/uncertain_init_pose.yaml tells the pipeline how far the initial pose may be off).
description: the demo tour with an initial pose off by 0.5 m and 5 deg
base: demo.yaml
init_pose_error: {xy_m: 0.5, yaw_deg: 5.0}
