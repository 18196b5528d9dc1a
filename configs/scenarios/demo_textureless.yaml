# Fault injection: the demo tour with every surface's texture gone for 4 s from 14 s (a stretch of fresh
# plaster and paint all round): only the geometry's edges, the lamps, the openings and the shading are
# left to track.
description: the demo tour with 4 s without surface texture (textureless fault)
base: demo.yaml
faults:
  textureless: [{start_s: 14.0, duration_s: 4.0}]
