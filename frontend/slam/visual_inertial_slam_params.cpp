#include "frontend/slam/visual_inertial_slam.hpp"

namespace mvp {

VisualInertialSlamParams VisualInertialSlamParams::fromConfig(const ConfigNode& node) {
  VisualInertialSlamParams p;
  p.extractor = OrbExtractorParams::fromConfig(node.child("extractor", true));
  p.initializer = MonocularMapInitializerParams::fromConfig(node.child("initializer", true));
  p.seeding = CrossCameraSeedingParams::fromConfig(node.child("initializer", true).child("seeding", true));
  p.tracking = LocalMapTrackingParams::fromConfig(node.child("tracking", true));
  p.triangulation = TemporalTriangulationParams::fromConfig(node.child("triangulation", true));
  p.fusion = PointFusionParams::fromConfig(node.child("fusion", true));
  p.fuse_points = node.get<bool>("fuse_points", p.fuse_points);
  p.culling = KeyFrameCullingParams::fromConfig(node.child("culling", true));
  p.cull_keyframes = node.get<bool>("cull_keyframes", p.cull_keyframes);
  p.local_ba = LocalBundleAdjustmentParams::fromConfig(node.child("local_ba", true));
  p.inertial = InertialInitParams::fromConfig(node.child("inertial", true));
  p.relocalization = RelocalizationParams::fromConfig(node.child("relocalization", true));
  p.relocalize = node.get<bool>("relocalize", p.relocalize);
  p.relocalization_interval_s = node.getInRange<double>("relocalization_interval_s", p.relocalization_interval_s, 0.0, 60.0);
  p.relocalization_radius_m = node.getInRange<double>("relocalization_radius_m", p.relocalization_radius_m, 0.1, 1000.0);
  p.map_view_radius_m = node.getInRange<double>("map_view_radius_m", p.map_view_radius_m, 0.0, 1000.0);
  p.cameras = node.get<std::vector<int>>("cameras", p.cameras);
  for (const int c : p.cameras) {
    if (c < 0 || c > 16) node.fail("cameras", "camera indices must lie in [0, 16]");
  }
  p.init_window_s = node.getInRange<double>("init_window_s", p.init_window_s, 0.05, 10.0);
  p.keyframe_max_interval_s = node.getInRange<double>("keyframe_max_interval_s", p.keyframe_max_interval_s, 0.05, 10.0);
  p.keyframe_min_interval_s = node.getInRange<double>("keyframe_min_interval_s", p.keyframe_min_interval_s, 0.0, 10.0);
  p.keyframe_tracked_ratio = node.getInRange<double>("keyframe_tracked_ratio", p.keyframe_tracked_ratio, 0.1, 1.0);
  p.keyframe_interval_before_imu_s =
      node.getInRange<double>("keyframe_interval_before_imu_s", p.keyframe_interval_before_imu_s, 0.0, 10.0);
  p.local_keyframes = node.getInRange<int>("local_keyframes", p.local_keyframes, 1, 200);
  p.triangulation_neighbours = node.getInRange<int>("triangulation_neighbours", p.triangulation_neighbours, 1, 100);
  p.local_ba_window = node.getInRange<int>("local_ba_window", p.local_ba_window, 2, 100);
  p.inertial_init_after_s = node.getInRange<double>("inertial_init_after_s", p.inertial_init_after_s, 0.5, 60.0);
  p.inertial_init_min_keyframes = node.getInRange<int>("inertial_init_min_keyframes", p.inertial_init_min_keyframes, 3, 1000);
  p.seeded_inertial_init_min_keyframes =
      node.getInRange<int>("seeded_inertial_init_min_keyframes", p.seeded_inertial_init_min_keyframes, 3, 1000);
  p.seeded_scale_check_interval_s =
      node.getInRange<double>("seeded_scale_check_interval_s", p.seeded_scale_check_interval_s, 0.0, 60.0);
  p.seeded_scale_confirm_sigma = node.getInRange<double>("seeded_scale_confirm_sigma", p.seeded_scale_confirm_sigma, 1e-4, 1.0);
  p.seeded_visual_position_sigma_m =
      node.getInRange<double>("seeded_visual_position_sigma_m", p.seeded_visual_position_sigma_m, 0.0, 10.0);
  p.inertial_refine_after_s = node.get<std::vector<double>>("inertial_refine_after_s", p.inertial_refine_after_s);
  p.refine_scale = node.get<bool>("refine_scale", p.refine_scale);
  p.full_ba_iterations = node.getInRange<int>("full_ba_iterations", p.full_ba_iterations, 1, 1000);
  p.point_min_found_ratio = node.getInRange<double>("point_min_found_ratio", p.point_min_found_ratio, 0.0, 1.0);
  p.max_premap_frames = node.getInRange<int>("max_premap_frames", p.max_premap_frames, 0, 100000);
  p.max_lost_s = node.getInRange<double>("max_lost_s", p.max_lost_s, 0.1, 60.0);
  p.inertial_tracking_prior = node.get<bool>("inertial_tracking_prior", p.inertial_tracking_prior);
  p.prior_rotation_floor_rad = node.getInRange<double>("prior_rotation_floor_rad", p.prior_rotation_floor_rad, 1e-6, 1.0);
  p.prior_translation_floor_m = node.getInRange<double>("prior_translation_floor_m", p.prior_translation_floor_m, 1e-6, 10.0);
  p.prior_velocity_sigma = node.getInRange<double>("prior_velocity_sigma", p.prior_velocity_sigma, 0.0, 10.0);
  p.min_inliers_inertial = node.getInRange<int>("min_inliers_inertial", p.min_inliers_inertial, 3, 100000);
  p.lost_keyframe_interval_s = node.getInRange<double>("lost_keyframe_interval_s", p.lost_keyframe_interval_s, 0.01, 10.0);
  p.max_dead_reckoning_s = node.getInRange<double>("max_dead_reckoning_s", p.max_dead_reckoning_s, 0.0, 1000.0);
  p.max_lost_before_imu_s = node.getInRange<double>("max_lost_before_imu_s", p.max_lost_before_imu_s, 0.0, 60.0);
  p.merge_maps = node.get<bool>("merge_maps", p.merge_maps);
  p.merge_max_gap_s = node.getInRange<double>("merge_max_gap_s", p.merge_max_gap_s, 0.0, 1000.0);
  p.loop_closing = LoopClosing::fromConfig(node.child("loop_closing", true));
  return p;
}

VisualInertialSlamParams::LoopClosing VisualInertialSlamParams::LoopClosing::fromConfig(const ConfigNode& node) {
  LoopClosing p;
  p.enabled = node.get<bool>("enabled", p.enabled);
  p.vocabulary = node.get<std::string>("vocabulary", p.vocabulary);
  p.detection = LoopDetectionParams::fromConfig(node.child("detection", true));
  p.correction = LoopCorrectionParams::fromConfig(node.child("correction", true));
  p.fusion_keyframes = node.getInRange<int>("fusion_keyframes", p.fusion_keyframes, 0, 100);
  p.consistent_fusion = node.get<bool>("consistent_fusion", p.consistent_fusion);
  p.global_ba = node.get<bool>("global_ba", p.global_ba);
  p.merge_maps = node.get<bool>("merge_maps", p.merge_maps);
  return p;
}

}  // namespace mvp
