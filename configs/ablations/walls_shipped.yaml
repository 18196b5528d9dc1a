# The full pipeline with the wall module's shipped operating point (configs/walls.yaml, the module's
# defaults) instead of the earlier one full.yaml keeps: local-map views of every keyframe within 10 m,
# 12 points per segment, gaps of 0.6-1.2 m bridged where no sight line passes (to at least 3 points
# beyond), view-angle and incidence tests, occlusion check across keyframes, crossing test, fused points'
# labels carried over, no withholding.
description: MVP-SLAM with the wall detection of configs/walls.yaml
base: ../full.yaml
modules:
  - name: slam
    params:
      slam: {map_view_radius_m: 10.0}
  - name: walls
    params:
      labels: {carry_over_fused: true, withholding: false}
      fit: {min_inliers: 12, max_gap_m: 0.6, max_closed_gap_m: 1.2, max_view_angle_deg: 60, max_incidence_deg: 75}
      occlusion: {across_keyframes: true}
      crossing: {enabled: true}
