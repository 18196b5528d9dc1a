#pragma once
// Measurement-level simulation for fast backend tests: 3D landmarks sampled on the site's surfaces and,
// per frame and camera, their noisy pixel observations (in the field of view, inside the mask, not
// occluded), without rendering a single image; plus the IMU and the ground truth of the same site.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/geometry/se3.hpp"
#include "core/imu.hpp"
#include "core/io/tum.hpp"
#include "core/rig.hpp"
#include "sim/simulated_site.hpp"
#include "sim/site_model.hpp"

namespace mvp::sim {

struct MeasurementOptions {
  double landmarks_per_m2 = 1.0;  // on every surface but lamps
  double pixel_sigma = 1.0;       // Gaussian pixel noise per axis
  double max_depth_m = 20.0;      // farther landmarks are not observed
  std::uint64_t seed = 1;
};

struct Landmark {
  Eigen::Vector3d p_world;
  Surface surface = Surface::Wall;
};

struct Observation {
  std::size_t landmark = 0;  // index into SimulatedMeasurements::landmarks
  Eigen::Vector2d pixel;     // noisy
};

struct MeasurementFrame {
  double t = 0;                                       // camera clock
  std::vector<std::vector<Observation>> cameras;      // per camera
};

struct SimulatedMeasurements {
  std::vector<Landmark> landmarks;
  std::vector<MeasurementFrame> frames;
  std::vector<ImuSample> imu;
  std::vector<StampedPose> ground_truth;  // cam0 at the frame times
};

// Samples landmarks on `model` and observes them with `cameras` at T_world_cam = pose(camera, t) for
// every t in `frame_times`.
SimulatedMeasurements observeSite(const SiteModel& model, const std::vector<RigCamera>& cameras,
                                  const std::vector<double>& frame_times,
                                  const std::function<SE3(std::size_t camera, double t)>& pose,
                                  const MeasurementOptions& options);

// The same for a scenario's site, with its IMU and ground truth.
SimulatedMeasurements simulateMeasurements(const SimulatedSite& site, const MeasurementOptions& options);

// landmarks.csv (`id,x,y,z,surface`) and observations.csv (`#timestamp [ns],camera,landmark,u,v`) in `dir`.
void writeMeasurements(const SimulatedMeasurements& measurements, const std::string& dir);

}  // namespace mvp::sim
