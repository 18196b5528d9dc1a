# Fault injection on the tour back to its start (demo_loop.yaml): the lights out for 4 s from 14 s, so the
# track is lost for good and a second map starts; at 39 s the second map walks into the first one's
# start. Map merging through place recognition joins them there when the inertial merge is off or
# refused (configs/ablations/vio_place_merge_only.yaml).
description: 45 s tour back to its start with 4 s of darkness (tracking loss, merging by place recognition)
base: demo_loop.yaml
faults:
  dark: [{start_s: 14.0, duration_s: 4.0}]
