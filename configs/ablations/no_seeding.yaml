# Ablation: no cross-camera metric seeding; the gyro-aided two-view initialization alone waits for the
# walk's parallax (configs/full.yaml before the seeding existed). Inertial map merging stays on.
description: full pipeline without the cross-camera seeding (gyro-aided two-view only)
base: ../full.yaml
modules:
  - name: slam
    params:
      slam:
        initializer: {strategies: [gyro_two_view]}
