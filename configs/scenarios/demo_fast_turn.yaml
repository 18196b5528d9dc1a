# Fault injection: the demo tour with a whip turn at 15 s, a full turn in 1.2 s (peak 470 deg/s, 20 deg
# a frame on average at 15 Hz), seen with a 20 ms exposure (a dim indoor site): away from the turn's
# axis the frames are smeared by up to ~9 deg. The fisheyes see the ceiling and floor round the vertical
# too, which a turn about it hardly moves, so configs/vio.yaml still tracked every frame.
description: the demo tour with a 360 deg whip turn in 1.2 s and motion blur (fast-turn fault)
base: demo.yaml
trajectory:
  tour: {waypoints: 6, standing_s: 6.0, turn_in_place_every_s: 40.0, fast_turns: [{start_s: 15.0, angle_deg: 360.0, duration_s: 1.2}]}
appearance: {motion_blur_exposure_s: 0.02}
