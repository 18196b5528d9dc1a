# Multi-camera visual-inertial SLAM (paper Sec. III-B) on both fisheyes and the IMU, no floor plan:
# the SLAM task. Anchored to the plan at init_pose.tum when the dataset has one.
description: visual-inertial SLAM on both cameras and the IMU (no floor plan)
pipeline:
  threads: 3            # one per module (cameras extracted in parallel); 0 = deterministic single thread
modules:
  - name: source
    type: asl_source
  - name: slam
    type: visual_inertial_slam
    params:
      # Frames tracked at most at 15 Hz (every other frame at the Hilti rate of 30 Hz), the others
      # interpolated: every frame at 30 Hz (configs/ablations/vio_every_frame.yaml) is within the 2-core
      # budget too (real-time factor up to 0.96) but no more accurate on any replay, and leaves no
      # headroom for the wall and plan modules (benchmarks/results/vio_replays.md). 0 = every frame.
      tracking_rate_hz: 15
      slam:
        cameras: []            # empty = every rig camera; [0] = cam0 only (the one-camera ablation)
        extractor: {features_per_camera: 1000}
        # Ours: at 30 Hz the two-view test passes at the first frame with just enough parallax, with
        # ~60 points that tracking loses within frames; 100 waits for a map that holds.
        # The "full" initialization: the cross-camera metric seeding, then the gyro-aided two-view
        # (rotation from the gyro, two-point RANSAC on the translation). Not followed by the standard
        # five-point one, as the paper orders them: on a start turning in place that one read the turn as a
        # translation and built a wrong map (APE 3D 11.8 m; configs/ablations/gyro_then_standard.yaml,
        # benchmarks/results/robustness.md).
        initializer: {camera: 0, two_view: {min_triangulated: 100}, strategies: [cross_camera_seed, gyro_two_view]}
        # Loop closing (docs/loop-closing.md): place recognition on the shipped ORB vocabulary, verification
        # on both fisheyes, the 4-DoF essential graph, then a full inertial BA. The essential graph alone
        # spreads the loop's drift evenly along the path and made floor_1 worse (APE 3D 0.323 against
        # 0.276 m open); with the BA after it 0.113 m (benchmarks/results/loops.md).
        loop_closing: {enabled: true, global_ba: true}
  - name: trajectory
    type: trajectory_sink
    params:
      file: trajectory.tum
      camera: 0
