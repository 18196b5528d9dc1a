#include "sim/measurement_simulation.hpp"

#include <gtest/gtest.h>

#include "sim/sim_rig.hpp"
#include "sim/tour_generator.hpp"

namespace mvp::sim {
namespace {

const std::string kRigDir = std::string(MVP_SOURCE_DIR) + "/configs/scenarios/demo_rig/";

// cam0 at 1.5 m looking along +x; a wall at x = 5 m and a 0.6 m box halfway between.
struct Scene {
  SiteModel model;
  SimRig rig = loadSimRig(kRigDir + "imucam.yaml", kRigDir + "imu.yaml", "", 0.3);
  Eigen::Vector3d box_centre{2.5, 0.0, 1.5};
  double box_half = 0.3;

  Scene() {
    model.addQuad({5, -5, 0}, {5, 5, 0}, {5, 5, 3}, {5, -5, 3}, {Surface::Wall, 1, -1});
    model.addBox(box_centre, Eigen::Vector3d::Constant(box_half), 0.0, {Surface::Clutter, 2, -1});
  }
  SE3 pose(std::size_t camera, double t) const {
    const SE3 T_world_cam0(cam0Attitude(0.05 * t, 0.0), Eigen::Vector3d(0.0, 0.1 * t, 1.5));
    return T_world_cam0 * rig.rig.camera(0).T_imu_cam.inverse() * rig.rig.camera(camera).T_imu_cam;
  }
  // Whether the segment from `a` to `b` passes through the box (slab test).
  bool throughBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    double t0 = 0.0;
    double t1 = 1.0;
    for (int k = 0; k < 3; ++k) {
      const double d = b[k] - a[k];
      const double lo = box_centre[k] - box_half - a[k];
      const double hi = box_centre[k] + box_half - a[k];
      if (std::abs(d) < 1e-12) {
        if (lo > 0 || hi < 0) return false;
        continue;
      }
      t0 = std::max(t0, std::min(lo / d, hi / d));
      t1 = std::min(t1, std::max(lo / d, hi / d));
    }
    return t0 < t1 - 1e-6;
  }
};

SimulatedMeasurements observe(const Scene& scene, double pixel_sigma) {
  MeasurementOptions options;
  options.landmarks_per_m2 = 20.0;
  options.pixel_sigma = pixel_sigma;
  return observeSite(scene.model, scene.rig.rig.cameras, {0.0, 1.0, 2.0},
                     [&scene](std::size_t c, double t) { return scene.pose(c, t); }, options);
}

TEST(MeasurementSimulation, NoiseFreeObservationsReprojectExactlyAtTheGroundTruthPose) {
  const Scene scene;
  const SimulatedMeasurements m = observe(scene, 0.0);
  ASSERT_EQ(m.frames.size(), 3u);
  std::size_t count = 0;
  for (const MeasurementFrame& frame : m.frames) {
    for (std::size_t c = 0; c < frame.cameras.size(); ++c) {
      const RigCamera& camera = scene.rig.rig.camera(c);
      for (const Observation& o : frame.cameras[c]) {
        Eigen::Vector2d uv;
        ASSERT_TRUE(camera.model->project(scene.pose(c, frame.t).inverse() * m.landmarks[o.landmark].p_world, &uv));
        EXPECT_NEAR((uv - o.pixel).norm(), 0.0, 1e-9);
        EXPECT_NE(camera.valid_mask.at<unsigned char>(static_cast<int>(std::lround(uv.y())),
                                                     static_cast<int>(std::lround(uv.x()))), 0);
        ++count;
      }
    }
  }
  EXPECT_GT(count, 500u);
}

TEST(MeasurementSimulation, OccludedLandmarksAreNotObserved) {
  const Scene scene;
  const SimulatedMeasurements m = observe(scene, 0.0);
  const MeasurementFrame& frame = m.frames.front();
  const SE3 T_world_cam0 = scene.pose(0, frame.t);
  std::vector<bool> seen(m.landmarks.size(), false);
  for (const Observation& o : frame.cameras[0]) seen[o.landmark] = true;
  std::size_t hidden_in_view = 0;
  std::size_t visible_wall = 0;
  for (std::size_t l = 0; l < m.landmarks.size(); ++l) {
    const Eigen::Vector3d& p = m.landmarks[l].p_world;
    if (m.landmarks[l].surface != Surface::Wall) continue;
    if (!scene.rig.rig.camera(0).model->inFieldOfView(T_world_cam0.inverse() * p)) continue;
    if (scene.throughBox(T_world_cam0.translation(), p)) {
      EXPECT_FALSE(seen[l]) << "landmark " << l << " behind the box is observed";
      ++hidden_in_view;
    } else if (seen[l]) {
      ++visible_wall;
    }
  }
  EXPECT_GT(hidden_in_view, 20u);  // the box does hide part of the wall
  EXPECT_GT(visible_wall, 100u);
}

TEST(MeasurementSimulation, PixelNoiseHasTheRequestedSpread) {
  const Scene scene;
  const SimulatedMeasurements exact = observe(scene, 0.0);
  const SimulatedMeasurements noisy = observe(scene, 1.5);
  double sum_squared = 0;
  std::size_t n = 0;
  for (std::size_t f = 0; f < exact.frames.size(); ++f) {
    // Same landmarks and the same visibility: only the pixels differ.
    const auto& a = exact.frames[f].cameras[0];
    const auto& b = noisy.frames[f].cameras[0];
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      sum_squared += (a[i].pixel - b[i].pixel).squaredNorm();
      n += 2;
    }
  }
  EXPECT_NEAR(std::sqrt(sum_squared / static_cast<double>(n)), 1.5, 0.1);
}

}  // namespace
}  // namespace mvp::sim
