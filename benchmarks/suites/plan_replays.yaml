# Floor-plan integration (issue 11's numbers): the full pipeline against the same pipeline without the
# plan, on the three replays of real Hilti trajectories and the floor_EG, floor_4 and floor_UG1 tours,
# each clipped to its first `clip_s` seconds. Needs ../shared/data to render them (a 120 s clip renders
# in about 10 minutes on 2 cores).
#   python3 scripts/plan_benchmark.py [--configs full,no_plan,no_propagation,...]
description: floor-plan integration on the replays and the floor_EG, floor_4 and floor_UG1 tours
scenarios:
  - floor_1-2025-05-05
  - floor_2-2025-05-05
  - floor_2-2025-10-28
  - tour_floor_EG
  - tour_floor_4
  - tour_floor_UG1
clip_s: 120
configs:
  full: ../../configs/full.yaml
  no_plan: ../../configs/ablations/no_plan.yaml
  no_propagation: ../../configs/ablations/no_propagation.yaml
  no_persistence: ../../configs/ablations/no_persistence.yaml
  isotropic_prior: ../../configs/ablations/isotropic_prior.yaml
  no_drift_gate: ../../configs/ablations/no_drift_gate.yaml
  walls_shipped: ../../configs/ablations/walls_shipped.yaml
  partition_guard: ../../configs/ablations/partition_guard.yaml
  soft_persistence: ../../configs/ablations/soft_persistence.yaml
  no_band_corners: ../../configs/ablations/no_band_corners.yaml
  stiff_yaw: ../../configs/ablations/stiff_yaw.yaml
  hidden_faces_compete: ../../configs/ablations/hidden_faces_compete.yaml
  walls_rescaled: ../../configs/ablations/walls_rescaled.yaml
  calibrated_drift: ../../configs/ablations/calibrated_drift.yaml
  seeded_loose_poses: ../../configs/ablations/seeded_loose_poses.yaml
