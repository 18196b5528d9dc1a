# Overlay: the plan graphs' drift model about three times stiffer in yaw (Step 1 and Step 2 alike:
# 0.2 mrad + 0.3 mrad/m + 0.002 x turn instead of 0.5 mrad + 1 mrad/m + 0.01 x turn). The shipped model
# lets the chain turn 1-2.6 deg in 20 s where the no-plan runs' yaw drifts 0.1 deg, so a short wall's
# angle error sets the window's yaw (docs/parameters.md, benchmarks/results/plan_yaw_model.md).
description: full pipeline with a stiffer yaw drift model in the plan graphs
base: ../full.yaml
modules:
  - name: plan
    params:
      mini_graph: {relative_sigma_yaw: 0.0002, relative_yaw_per_m: 0.0003, relative_yaw_per_rad: 0.002}
      propagation: {relative_sigma_yaw: 0.0002, relative_yaw_per_m: 0.0003, relative_yaw_per_rad: 0.002}
