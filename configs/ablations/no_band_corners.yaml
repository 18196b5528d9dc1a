# Ablation: the cross-camera seeding with its own corners in the band the two fisheyes share, pooled
# over the last second of frames (the seeding as built, and as configs/vio.yaml runs it). With them the
# Hilti rig reaches metric scale at 2.0-2.9 s on all 18 runs of benchmarks/results/robustness_hilti.md;
# configs/full.yaml turns them off because its seeded 120 s runs came out worse, with the plan
# and without it (docs/frontend.md, "Pooling over frames").
description: full pipeline with the cross-camera seeding's band corners on
base: ../full.yaml
modules:
  - name: slam
    params:
      slam:
        initializer: {seeding: {band_corners: 100}}
