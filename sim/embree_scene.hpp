#pragma once
// The site's triangles in an Embree scene (one device, built once): ray casting for the renderer and
// line-of-sight tests for the measurement simulation.
#include <embree3/rtcore.h>

#include <Eigen/Core>

#include "sim/site_model.hpp"

namespace mvp::sim {

class EmbreeScene {
 public:
  explicit EmbreeScene(const SiteModel& model);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene handle() const { return scene_; }
  // True when a surface lies between `from` and `to`, not counting the last `end_margin` metres (a point
  // on a surface does not hide itself).
  bool occluded(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double end_margin = 1e-3) const;

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

}  // namespace mvp::sim
