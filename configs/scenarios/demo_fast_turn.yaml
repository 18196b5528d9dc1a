# Fault injection: the demo tour with a whip turn at 15 s, a full turn in 1.2 s (peak 470 deg/s, 20 deg
# a frame on average at 15 Hz), fast enough that the frames during it cannot be tracked and the SLAM has
# to carry on through the IMU (and, lost for longer than a map is kept, merge the next map back).
description: the demo tour with a 360 deg whip turn in 1.2 s (tracking loss, recovery)
base: demo.yaml
trajectory:
  tour: {waypoints: 6, standing_s: 6.0, turn_in_place_every_s: 40.0, fast_turns: [{start_s: 15.0, angle_deg: 360.0, duration_s: 1.2}]}
