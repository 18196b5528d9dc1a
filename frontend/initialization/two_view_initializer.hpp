#pragma once
// Monocular two-view initialization on bearings: OpenGV's central relative pose inside RANSAC
// (Stewenius 5-point by default), refined geometrically on the inliers (relative_pose_refinement), then
// triangulation of the inliers with cheirality, parallax and ray-error checks. The scale is fixed by
// convention: the baseline between the two views has length 1 (inertial initialization later gives the
// metric scale). Bearings are unit rays of any camera model, so wide-angle rays take part like others.
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/geometry/se3.hpp"

namespace mvp {

struct TwoViewInitializerParams {
  enum class Solver { kStewenius, kNister, kSevenPoint, kEightPoint };
  Solver solver = Solver::kStewenius;
  double inlier_angle_deg = 0.4;   // ~1.6 px at the demo lens's 232 px/rad (half resolution)
  int max_iterations = 1000;       // OpenGV's RANSAC default
  double min_parallax_deg = 1.0;   // ORB-SLAM3
  int min_triangulated = 50;       // ORB-SLAM3 monocular initialization
  double min_inlier_ratio = 0.5;

  // Keys: solver (stewenius | nister | seven_point | eight_point), inlier_angle_deg, max_iterations,
  // min_parallax_deg, min_triangulated, min_inlier_ratio; all optional.
  static TwoViewInitializerParams fromConfig(const ConfigNode& node);
};

struct TwoViewResult {
  bool success = false;
  std::string failure;                 // why not, when !success
  SE3 T_a_b;                           // pose of view b in view a, |t| = 1
  std::vector<bool> inliers;           // per correspondence
  std::vector<bool> triangulated;      // per correspondence: points[i] is valid
  std::vector<Eigen::Vector3d> points; // in frame a, per correspondence
  std::size_t inlier_count = 0;
  std::size_t triangulated_count = 0;
  double median_parallax_deg = 0.0;
};

// bearings_a[i] and bearings_b[i] are one correspondence (unit vectors). Deterministic (fixed seed).
TwoViewResult initializeTwoView(const std::vector<Eigen::Vector3d>& bearings_a,
                                const std::vector<Eigen::Vector3d>& bearings_b,
                                const TwoViewInitializerParams& params);

// The gyro-aided variant: the rotation R_a_b (view b in view a) is given, so RANSAC fits only the
// translation direction from two correspondences (OpenGV's TranslationOnlySacProblem); refinement,
// triangulation and the checks are the same. No homography/fundamental choice and no rotation to
// confuse with translation at low parallax.
TwoViewResult initializeTwoViewWithRotation(const std::vector<Eigen::Vector3d>& bearings_a,
                                            const std::vector<Eigen::Vector3d>& bearings_b, const Eigen::Matrix3d& R_a_b,
                                            const TwoViewInitializerParams& params);

}  // namespace mvp
