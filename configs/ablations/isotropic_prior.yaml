# Ablation: the anisotropic priors made (nearly) isotropic, s = tau: along the walls about as stiff as
# across them, in the propagation graph (tau 1) and in local BA (tau 50).
description: full pipeline with isotropic plan priors (s = tau)
base: ../full.yaml
modules:
  - name: plan
    params:
      propagation: {prior: {s: 1.0}}
  - name: slam
    params:
      slam:
        local_ba: {plan_prior: {s: 50.0}}
