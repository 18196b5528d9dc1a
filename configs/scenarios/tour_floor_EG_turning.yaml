# The floor_EG tour starting with a full turn in place (7 s at 0.9 rad/s about cam0's centre) instead of
# standing still: the initialization and robustness table's start without parallax on a ground floor.
# Needs the ../shared/data folder of the development setup.
description: generated tour on floor_EG.png starting with a full turn in place
base: tour_floor_EG.yaml
trajectory:
  tour: {start_turn_deg: 360.0}
