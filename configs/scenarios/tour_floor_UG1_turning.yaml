# The floor_UG1 tour starting with a full turn in place (7 s at 0.9 rad/s about cam0's centre) instead of
# standing still: the initialization and robustness table's start without parallax underground.
# Needs the ../shared/data folder of the development setup.
description: generated tour on floor_UG1.png starting with a full turn in place
base: tour_floor_UG1.yaml
trajectory:
  tour: {start_turn_deg: 360.0}
