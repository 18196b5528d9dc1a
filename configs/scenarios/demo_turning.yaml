# The demo tour starting with a full turn in place (7 s at 0.9 rad/s) instead of standing still: the
# initialization sees the views rotate with no parallax (the turn is about cam0's centre) until the walk.
description: the demo tour starting with a full turn in place
base: demo.yaml
trajectory:
  tour: {start_turn_deg: 360.0}
