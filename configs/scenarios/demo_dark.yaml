# Fault injection: the demo tour with the lights out for 4 s from 14 s, longer than the 3 s a lost map is
# kept, so the track is lost for good, a second map starts after the dark and inertial map merging has
# to join it to the first (configs/ablations/reduced_init.yaml leaves the two apart).
description: the demo tour with 4 s of darkness (tracking loss, map merging)
base: demo.yaml
faults:
  dark: [{start_s: 14.0, duration_s: 4.0}]
