#pragma once
// The features of one image of one rig camera: ORB keypoints (pixels at pyramid level 0, `octave` = the
// pyramid level they were detected at, `angle` in degrees), their 256-bit descriptors, the unit bearing
// of each keypoint through the camera model, and a grid index for radius searches.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "frontend/features/feature_grid.hpp"
#include "frontend/features/scale_pyramid.hpp"

namespace mvp {

struct CameraFeatures {
  int camera = 0;                          // index in the rig
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;                     // one CV_8UC1 row of 32 bytes per keypoint
  std::vector<Eigen::Vector3d> bearings;   // unit vectors in the camera frame
  ScalePyramid pyramid;
  FeatureGrid grid;

  std::size_t size() const { return keypoints.size(); }
  const unsigned char* descriptor(std::size_t i) const { return descriptors.ptr<unsigned char>(static_cast<int>(i)); }
};

}  // namespace mvp
