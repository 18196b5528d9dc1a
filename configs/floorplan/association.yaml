# Drift-aware association (paper Sec. III-C, Table "Key parameters"); read by AssociationParams::fromConfig.
# Paper values first; the ones below the line are this project's choices (docs/parameters.md).
w_angle: 6.0            # 1/rad
w_distance: 1.0         # 1/m
w_overlap: 1.0
gate_d0_m: 1.0
gate_alpha: 0.1
cap_exterior_m: 5.0
cap_interior_m: 2.5
d_sat_m: 1.0
l_min_m: 15.0
l_max_m: 40.0
runner_up_margin: 1.6
parallel_dot: 0.9
# --- choices where the paper gives no value
cap_column_m: 2.5
ceiling_exterior: 1.5
ceiling_interior: 1.2
ceiling_column: 1.0
competitor_distance_ratio: 2.0
competitor_distance_m: 0.1
competitor_angle_deg: 20.0
initial_length_m: 0.0
cavity_width_m: 0.2      # faces looking into a narrower gap are no candidates (cavity_faces.hpp)
