# Ablation: the cross-camera seeding on ORB features only, without its own corners in the band the two
# fisheyes share (the full pipeline before 2026-12-23). The Hilti rig's band holds no ORB keypoint, so
# it never seeds there: the gyro-aided two-view builds every map, walking starts reach metric scale at
# 2.1-2.8 s, starts at rest or turning in place only once walking gives parallax (8.6-14.9 s), and a
# turning start can dead-reckon off (benchmarks/results/robustness_hilti.md).
description: full pipeline without the cross-camera seeding's band corners
base: ../full.yaml
modules:
  - name: slam
    params:
      slam:
        initializer: {seeding: {band_corners: 0}}
