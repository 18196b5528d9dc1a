# MVP-SLAM (the paper's system, Localization mode): the multi-camera visual-inertial SLAM anchored to the
# plan at init_pose.tum, semantic wall detection, and the multi-stage floor-plan integration (Sec. III-D):
# every committed wall-to-plan association is aligned (Step 1), propagated and written back (Step 2) and
# kept as a prior of later inertial BAs (Step 3). Paper defaults throughout (docs/parameters.md).
description: MVP-SLAM, the full pipeline (SLAM + walls + floor-plan integration)
base: walls.yaml
modules:
  # The plan integration keeps the wall module's earlier operating point (local-map views, 20 points per
  # segment split at every gap over 0.6 m, no view-angle tests, no occlusion check across keyframes, no
  # crossing test, no photometric check, labels of fused points lost, new points withheld): with the new one (walls.yaml) its matches on the e2e
  # short sequence were all right, yet the write-back left the plan-frame APE 2 cm worse than without
  # the plan, where the earlier walls improve it by 2.5 cm. That is issue 11's write-back problem
  # (docs/walls.md).
  # The cross-camera seeding runs with its band corners (the Hilti rig's thin band holds no ORB
  # keypoint), only while the rig stands or turns (seeding.max_accel_stddev): metric scale within 3 s
  # on all 18 runs of the Hilti-rig table; configs/ablations/no_band_corners.yaml turns the corners off.
  - name: slam
    params:
      slam:
        map_view_radius_m: 0.0
  - name: walls
    params:
      labels: {carry_over_fused: false, withholding: true}
      fit: {min_inliers: 20, max_gap_m: 0.6, max_closed_gap_m: 0.6, max_view_angle_deg: 90, max_incidence_deg: 90}
      occlusion: {across_keyframes: false}
      crossing: {enabled: false}
      photometric: {enabled: false}
  - name: plan
    type: plan_integration
    params:
      plan: floorplan.png
      association: {}   # the paper's association parameters (association_params.hpp)
      mini_graph: {}    # Step 1 edge sigmas (plan_mini_graph.hpp)
      propagation: {}   # Step 2 window and the propagation prior profile (tau 1, lambda_r 1e3)
      propagate: true
      min_observers: 3
      min_overlap: 0.5    # of the detected extent on the matched face
      max_turn_deg: 2.0   # largest yaw correction one match may make
      max_disagreement_m: 0.1   # a match the earlier corrections contradict is not committed
      plan_tolerance_m: {exterior: 0.02, interior: 0.04, column: 0.04}   # as-built deviation from the plan
