# Overlay: a seeded map's keyframes held at 1 cm instead of 2 mm in the inertial-only MAP until the IMU
# first measures its scale (slam.seeded_visual_position_sigma_m). Tracked against the points the seed put
# at one guessed range, their path is bent, and at 2 mm the MAP can read the bend as an accelerometer
# bias (0.05-0.46 m/s^2 on floor_2-2025-10-28 seed 1, against the simulator's ~0.07; one of the
# three above 0.4 lost tracking and dead-reckoned 18 m off). Not the default:
# benchmarks/results/seeded_init_sigma_2026-12-24.md.
description: full pipeline with a seeded map's poses held loosely in its first IMU initialization
base: ../full.yaml
modules:
  - name: slam
    params:
      slam:
        seeded_visual_position_sigma_m: 0.01
