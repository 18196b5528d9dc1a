# The demo site walked round and back to where the tour started (near it again at 39 s): the loop
# closure's test sequence. The tour's own seed is pinned: most tours of this site need over 90 s to return.
description: 45 s tour of the generated site that returns to its start (no external data)
base: demo.yaml
trajectory:
  tour: {waypoints: 3, standing_s: 6.0, turn_in_place_every_s: 40.0, return_to_start: true, seed: 1}
duration_s: 45.0
