# Overlay: the plan graphs' translation drift model set to the drift the no-plan runs measure (Step 1 and
# Step 2 alike: 3 mm + 1.2 cm/m per edge instead of 5 mm + 2 cm/m). Accumulated over a walk the shipped
# model is 1.2-1.7 times the no-plan runs' relative error (0.012 m over 1 m ... 0.098 m over 32 m, pooled
# over the suite), about twice it on the tours, so Step 1 gives the drift more of a wall's offset than the
# estimate can have (docs/parameters.md).
description: full pipeline with the plan graphs' translation drift model at the measured drift
base: ../full.yaml
modules:
  - name: plan
    params:
      mini_graph: {relative_sigma_translation: 0.003, relative_translation_per_m: 0.012}
      propagation: {relative_sigma_translation: 0.003, relative_translation_per_m: 0.012}
