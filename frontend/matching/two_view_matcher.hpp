#pragma once
// Matching between two images without a map: for two-view initialization (a window around where a
// keypoint's bearing, turned by the predicted rotation, lands in the other image) and for triangulating
// new points between keyframes of known relative pose (the epipolar plane of each bearing). Both work on
// unit bearings, so rays beyond 90 degrees off-axis are handled like any other.
#include <Eigen/Core>
#include <vector>

#include "core/camera/camera_model.hpp"
#include "core/config/config.hpp"
#include "core/geometry/se3.hpp"
#include "frontend/features/camera_features.hpp"

namespace mvp {

struct BearingMatch {
  int a = 0;  // keypoint in the first image
  int b = 0;  // keypoint in the second
  int distance = 0;
};

struct WindowMatcherParams {
  double window_px = 100.0;  // ORB-SLAM3 monocular initialization window
  int max_distance = 50;     // ORB-SLAM3 TH_LOW
  double ratio = 0.9;        // ORB-SLAM3 initialization nnratio

  static WindowMatcherParams fromConfig(const ConfigNode& node);
};

struct EpipolarMatcherParams {
  double max_angle_deg = 0.5;  // angle of the second bearing from the first one's epipolar plane
  int max_distance = 50;
  double ratio = 0.6;          // ORB-SLAM3 triangulation search
  int level_window = 1;

  static EpipolarMatcherParams fromConfig(const ConfigNode& node);
};

// Keypoints of `a` searched in `b` (same pyramid level) around the projection into `b`'s camera of their
// bearing rotated by R_b_a (the gyro's rotation between the frames; identity without one). Each keypoint
// of `b` keeps at most its closest match.
std::vector<BearingMatch> matchInWindow(const CameraFeatures& a, const CameraFeatures& b, const CameraModel& camera_b,
                                        const Eigen::Matrix3d& R_b_a, const WindowMatcherParams& params);

// Angle (radians) of bearing f_b from the epipolar plane of bearing f_a, with T_b_a the pose of camera a
// in camera b. Zero for a perfect correspondence.
double epipolarAngle(const Eigen::Vector3d& f_a, const Eigen::Vector3d& f_b, const SE3& T_b_a);

// Every keypoint of `a` against the keypoints of `b` near its epipolar plane; keypoints marked in
// `skip_a` / `skip_b` (e.g. already observing a map point) are left out when those are given.
std::vector<BearingMatch> matchAlongEpipolar(const CameraFeatures& a, const CameraFeatures& b, const SE3& T_b_a,
                                             const EpipolarMatcherParams& params,
                                             const std::vector<bool>* skip_a = nullptr,
                                             const std::vector<bool>* skip_b = nullptr);

}  // namespace mvp
