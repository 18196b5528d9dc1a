#pragma once
// A 3D landmark of the map and what matching needs to find it again: its most distinctive descriptor,
// the mean viewing direction and the distance range over which its ORB scale can be re-detected.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry/se3.hpp"
#include "frontend/features/scale_pyramid.hpp"
#include "frontend/map/map_ids.hpp"

namespace mvp {

struct MapPoint {
  MapPointId id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world frame, metres
  cv::Mat descriptor;                                  // 1 x 32 bytes
  std::vector<Observation> observations;
  // The observation that created the point: its camera is the one the point is searched in while it
  // stays in that camera's field of view (Sec. III-B), its level sets the scale range.
  Observation reference;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();    // mean unit direction from the observing cameras to the point
  double min_distance = 0.0;                           // scale invariance range, metres
  double max_distance = 0.0;
  // Tracking statistics for culling: frames that should have seen it, frames that matched it.
  int visible = 1;
  int found = 1;

  int creatingCamera() const { return reference.camera; }
  // A motion of the world (loop, plan or BA correction): the position and the viewing direction follow it.
  void move(const SE3& motion) {
    position = motion * position;
    normal = motion.rotation() * normal;
  }
  // The pyramid level at which a camera `distance` metres away should detect the point.
  int predictLevel(double distance, const ScalePyramid& pyramid) const;
};

}  // namespace mvp
