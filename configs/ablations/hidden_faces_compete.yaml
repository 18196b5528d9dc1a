# Ablation: a plan face hidden behind the best candidate (facing the same way, more than 0.2 m behind it,
# within its extent) stays a rival in the association's runner-up and competitor tests, as before
# 2026-12-23 (floorplan/association_params.hpp, docs/floorplan.md).
description: full pipeline, faces hidden behind the best one still rivals in the association
base: ../full.yaml
modules:
  - name: plan
    params:
      association: {hidden_faces_compete: true}
