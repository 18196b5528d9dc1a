#include "frontend/initialization/cross_camera_seeding.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/config/config.hpp"
#include "core/error.hpp"
#include "tests/backend/synthetic_vi_scene.hpp"

namespace mvp {
namespace {

constexpr double kSphereRadius = 2.0;  // the scene: a textured sphere about the IMU

// Value noise on a 3 cm lattice, trilinear between hashed lattice values: texture at every scale the
// 7 x 7 patches see, and no repetition along an epipolar curve.
double lattice(std::int64_t x, std::int64_t y, std::int64_t z) {
  std::uint64_t h = static_cast<std::uint64_t>(x * 73856093 ^ y * 19349663 ^ z * 83492791);
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  return static_cast<double>(h % 1000) / 1000.0;
}

double texture(const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = p / 0.03;
  const Eigen::Vector3d f = q.array().floor();
  const Eigen::Vector3d w = q - f;
  double value = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const int dx = corner & 1, dy = (corner >> 1) & 1, dz = (corner >> 2) & 1;
    const double weight = (dx ? w.x() : 1 - w.x()) * (dy ? w.y() : 1 - w.y()) * (dz ? w.z() : 1 - w.z());
    value += weight * lattice(static_cast<std::int64_t>(f.x()) + dx, static_cast<std::int64_t>(f.y()) + dy,
                              static_cast<std::int64_t>(f.z()) + dz);
  }
  return 40.0 + 170.0 * value;
}

// Where the ray from `origin` along `direction` (unit) leaves the sphere.
Eigen::Vector3d onSphere(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  const double b = origin.dot(direction);
  return origin + (-b + std::sqrt(b * b - origin.squaredNorm() + kSphereRadius * kSphereRadius)) * direction;
}

cv::Mat render(const RigCamera& camera, bool textured) {
  const CameraModel& model = *camera.model;
  cv::Mat image(model.height(), model.width(), CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      Eigen::Vector3d bearing;
      if (!model.unproject(Eigen::Vector2d(u, v), &bearing)) continue;
      const Eigen::Vector3d p = onSphere(camera.T_imu_cam.translation(), camera.T_imu_cam.rotation() * bearing.normalized());
      image.at<unsigned char>(v, u) = static_cast<unsigned char>(textured ? texture(p) : 128.0);
    }
  }
  return image;
}

// Features of camera `c` on a 6 px grid over the band the other camera sees (or, `in_band` false, over
// the rest of its image).
CameraFeatures bandFeatures(const Rig& rig, int c, bool in_band = true) {
  const RigCamera& camera = rig.cameras[static_cast<std::size_t>(c)];
  const RigCamera& other = rig.cameras[static_cast<std::size_t>(1 - c)];
  const SE3 T_other_camera = other.T_imu_cam.inverse() * camera.T_imu_cam;
  CameraFeatures features;
  features.camera = c;
  for (int v = 8; v < camera.model->height() - 8; v += 6) {
    for (int u = 8; u < camera.model->width() - 8; u += 6) {
      Eigen::Vector3d bearing;
      Eigen::Vector2d uv;
      if (!camera.model->unproject(Eigen::Vector2d(u, v), &bearing)) continue;
      if (other.model->project(T_other_camera * (50.0 * bearing.normalized()), &uv) != in_band) continue;
      features.keypoints.emplace_back(static_cast<float>(u), static_cast<float>(v), 7.0f);
      features.bearings.push_back(bearing.normalized());
    }
  }
  features.descriptors = cv::Mat::zeros(static_cast<int>(features.size()), 32, CV_8UC1);
  return features;
}

double trueRange(const RigCamera& camera, const Eigen::Vector3d& bearing) {
  const Eigen::Vector3d origin = camera.T_imu_cam.translation();
  return (onSphere(origin, camera.T_imu_cam.rotation() * bearing) - origin).norm();
}

struct Scene {
  Rig rig = test::backToBackRig();
  RigFrame frame;
  std::vector<cv::Mat> images;

  explicit Scene(bool textured) {
    frame.t = 1.0;
    for (int c = 0; c < 2; ++c) {
      frame.cameras.push_back(bandFeatures(rig, c));
      images.push_back(render(rig.cameras[static_cast<std::size_t>(c)], textured));
    }
  }
};

TEST(CrossCameraSeeding, FindsTheRangesOfBandFeaturesInTheOtherCamera) {
  const Scene scene(true);
  const CrossCameraSeedingParams params;
  const CrossCameraMatches found = matchAcrossCameras(scene.frame.cameras[0], scene.images[0], scene.images[1], scene.rig, params);
  ASSERT_GT(found.band_features, 100u);
  ASSERT_GT(found.matches.size(), found.band_features / 4) << "of " << found.band_features;
  std::size_t close = 0;
  for (const CrossCameraMatch& m : found.matches) {
    const double truth = trueRange(scene.rig.cameras[0], scene.frame.cameras[0].bearings[static_cast<std::size_t>(m.front)]);
    if (std::abs(m.range_m / truth - 1.0) < 0.2) ++close;
    EXPECT_GE(m.ncc, params.min_ncc);
  }
  // A 4 cm baseline at 2 m moves the match by ~4 px over the whole depth range: most ranges are good
  // to 20 %, the median to a few per cent.
  EXPECT_GT(static_cast<double>(close), 0.8 * static_cast<double>(found.matches.size()));
  EXPECT_NEAR(found.median_range_m, kSphereRadius, 0.1 * kSphereRadius);
}

TEST(CrossCameraSeeding, SeedsOneKeyFrameWithEveryFeatureAndTheMeasuredRanges) {
  const Scene scene(true);
  Map map(0);
  const SeededMapResult result = seedMapFromOneFrame(map, scene.frame, scene.images, scene.rig, SE3(), CrossCameraSeedingParams{});
  ASSERT_TRUE(result.success) << result.failure;
  EXPECT_EQ(map.keyFrames().size(), 1u);
  EXPECT_EQ(result.points, scene.frame.cameras[0].size() + scene.frame.cameras[1].size());
  EXPECT_EQ(map.mapPoints().size(), result.points);
  EXPECT_EQ(result.corner_matches, 0u);  // the features gave enough: no corners searched
  EXPECT_EQ(result.points - result.unmeasured.size(), result.matches);
  EXPECT_NEAR(result.median_range_m, kSphereRadius, 0.1 * kSphereRadius);
  // A point at the median range lies at that distance from its camera.
  const MapPoint& guessed = map.mapPoint(result.unmeasured.front());
  const RigCamera& camera = scene.rig.cameras[static_cast<std::size_t>(guessed.reference.camera)];
  EXPECT_NEAR((guessed.position - camera.T_imu_cam.translation()).norm(), result.median_range_m, 1e-9);
}

TEST(CrossCameraSeeding, TheBandMaskHoldsThePixelsBothCamerasSee) {
  const Rig rig = test::backToBackRig();
  const CrossCameraSeedingParams params;
  const std::vector<cv::Mat> masks = sharedBandMasks(rig, params);
  ASSERT_EQ(masks.size(), rig.cameras.size());
  for (int c = 0; c < 2; ++c) {
    const RigCamera& camera = rig.cameras[static_cast<std::size_t>(c)];
    const RigCamera& other = rig.cameras[static_cast<std::size_t>(1 - c)];
    const SE3 T_other_camera = other.T_imu_cam.inverse() * camera.T_imu_cam;
    const cv::Mat& mask = masks[static_cast<std::size_t>(c)];
    ASSERT_EQ(mask.rows, camera.model->height());
    std::size_t inside = 0, outside = 0;
    for (int v = 0; v < mask.rows; v += 3) {
      for (int u = 0; u < mask.cols; u += 3) {
        Eigen::Vector3d ray;
        Eigen::Vector2d uv;
        const bool both = camera.model->unproject(Eigen::Vector2d(u, v), &ray) &&
                          other.model->project(T_other_camera * (params.max_depth_m * ray.normalized()), &uv);
        if (mask.at<unsigned char>(v, u) != 0) {
          EXPECT_TRUE(both) << u << ", " << v;
          ++inside;
        } else if (both) {
          ++outside;  // within a patch of the image border
        }
      }
    }
    EXPECT_GT(inside, 100u);
    EXPECT_LT(outside, inside);
  }
}

TEST(CrossCameraSeeding, TheBandsOwnCornersSeedWhereTheFrameHasNoFeatureInIt) {
  Scene scene(true);
  std::size_t features = 0;
  for (int c = 0; c < 2; ++c) {  // ORB finds nothing in a thin band
    scene.frame.cameras[static_cast<std::size_t>(c)] = bandFeatures(scene.rig, c, false);
    features += scene.frame.cameras[static_cast<std::size_t>(c)].size();
  }
  Map map(0);
  const SeededMapResult result = seedMapFromOneFrame(map, scene.frame, scene.images, scene.rig, SE3(), CrossCameraSeedingParams{});
  ASSERT_TRUE(result.success) << result.failure;
  EXPECT_EQ(result.matches, result.corner_matches);
  EXPECT_GE(result.matches, 10u);
  EXPECT_NEAR(result.median_range_m, kSphereRadius, 0.1 * kSphereRadius);
  EXPECT_EQ(result.points, features);
  EXPECT_EQ(result.unmeasured.size(), features);  // all at the corners' median range

  RigFrame featureless = scene.frame;
  for (CameraFeatures& f : featureless.cameras) f = CameraFeatures{};
  EXPECT_FALSE(seedMapFromOneFrame(map, featureless, scene.images, scene.rig, SE3(), CrossCameraSeedingParams{}).success);

  CrossCameraSeedingParams orb_only;
  orb_only.band_corners = 0;
  Map untouched(0);
  EXPECT_FALSE(seedMapFromOneFrame(untouched, scene.frame, scene.images, scene.rig, SE3(), orb_only).success);
  EXPECT_TRUE(untouched.keyFrames().empty());
}

TEST(CrossCameraSeeding, AFrameShortOfMatchesSeedsWithTheRangesOfEarlierFrames) {
  const Scene scene(true);
  Map alone(0);
  CrossCameraSeedingParams params;
  params.band_corners = 0;  // the frame's features only: a higher min_matches would search corners too
  const std::size_t own = seedMapFromOneFrame(alone, scene.frame, scene.images, scene.rig, SE3(), params).ranges.size();
  ASSERT_GT(own, 10u);
  params.min_matches = static_cast<int>(own) + 5;
  Map map(0);
  const SeededMapResult short_alone = seedMapFromOneFrame(map, scene.frame, scene.images, scene.rig, SE3(), params);
  EXPECT_FALSE(short_alone.success);
  ASSERT_EQ(short_alone.ranges.size(), own);  // the caller pools them
  EXPECT_TRUE(map.keyFrames().empty());

  // Five corners of an earlier frame the current one did not find, and one it found again (its stale
  // range must give way to the fresh one).
  std::vector<BandRange> earlier;
  for (int i = 0; i < 5; ++i) earlier.push_back({1, cv::Point2f(20.0f * static_cast<float>(i), 1.0f), kSphereRadius, 0.9});
  const BandRange& again = short_alone.ranges.front();
  earlier.push_back({again.camera, again.pixel + cv::Point2f(1.0f, 0.0f), 50.0, 0.9});
  const SeededMapResult pooled = seedMapFromOneFrame(map, scene.frame, scene.images, scene.rig, SE3(), params, nullptr, earlier);
  ASSERT_TRUE(pooled.success) << pooled.failure;
  EXPECT_EQ(pooled.pooled, 5u);
  EXPECT_EQ(pooled.matches, own + 5);
  EXPECT_NEAR(pooled.median_range_m, kSphereRadius, 0.1 * kSphereRadius);
  EXPECT_EQ(pooled.points - pooled.unmeasured.size(), pooled.ranges.size());  // only this frame's features are placed
}

TEST(CrossCameraSeeding, MergedRangesKeepOneEntryPerCornerAndCamera) {
  const std::vector<BandRange> earlier{{0, {10.0f, 10.0f}, 1.0, 0.0}, {1, {10.0f, 10.0f}, 1.5, 0.0}, {0, {40.0f, 10.0f}, 3.0, 0.0}};
  const std::vector<BandRange> fresh{{0, {11.5f, 10.0f}, 2.0, 0.1}};
  const std::vector<BandRange> merged = mergeBandRanges(earlier, fresh, 2.0);
  ASSERT_EQ(merged.size(), 3u);  // camera 0's corner at (10, 10) found again; camera 1's is another corner
  EXPECT_DOUBLE_EQ(merged[0].range_m, 1.5);
  EXPECT_DOUBLE_EQ(merged[1].range_m, 3.0);
  EXPECT_DOUBLE_EQ(merged[2].range_m, 2.0);
  EXPECT_EQ(mergeBandRanges(earlier, fresh, 1.0).size(), 4u);
}

TEST(CrossCameraSeeding, AFlatSceneSeedsNothingAndLeavesTheMapAlone) {
  const Scene scene(false);
  Map map(0);
  const SeededMapResult result = seedMapFromOneFrame(map, scene.frame, scene.images, scene.rig, SE3(), CrossCameraSeedingParams{});
  EXPECT_FALSE(result.success);
  EXPECT_NE(result.failure.find("cross-camera matches"), std::string::npos) << result.failure;
  EXPECT_TRUE(map.keyFrames().empty());
  EXPECT_TRUE(map.mapPoints().empty());
}

TEST(CrossCameraSeeding, ConfigAndBadInput) {
  const CrossCameraSeedingParams p = CrossCameraSeedingParams::fromConfig(
      Config::fromString("{min_depth_m: 0.5, depth_hypotheses: 32, after_loss: true, band_corners: 40, "
                         "band_corner_min_ncc: 0.8, pool_window_s: 0.5, pool_merge_px: 3, max_accel_stddev: 0.5, "
                         "still_window_s: 0.2}",
                         "t.yaml").root());
  EXPECT_DOUBLE_EQ(p.min_depth_m, 0.5);
  EXPECT_EQ(p.band_corners, 40);
  EXPECT_DOUBLE_EQ(p.band_corner_min_ncc, 0.8);
  EXPECT_EQ(p.depth_hypotheses, 32);
  EXPECT_TRUE(p.after_loss);
  EXPECT_DOUBLE_EQ(p.pool_window_s, 0.5);
  EXPECT_DOUBLE_EQ(p.pool_merge_px, 3.0);
  EXPECT_DOUBLE_EQ(p.max_accel_stddev, 0.5);
  EXPECT_DOUBLE_EQ(p.still_window_s, 0.2);
  EXPECT_THROW(CrossCameraSeedingParams::fromConfig(Config::fromString("{pool_window_s: -1}", "t.yaml").root()), Error);
  EXPECT_THROW(CrossCameraSeedingParams::fromConfig(Config::fromString("{max_accel_stddev: -0.1}", "t.yaml").root()), Error);
  EXPECT_THROW(CrossCameraSeedingParams::fromConfig(Config::fromString("{still_window_s: 0}", "t.yaml").root()), Error);
  EXPECT_THROW(CrossCameraSeedingParams::fromConfig(Config::fromString("{back_camera: 0}", "t.yaml").root()), Error);
  EXPECT_THROW(CrossCameraSeedingParams::fromConfig(Config::fromString("{min_depth_m: 5, max_depth_m: 2}", "t.yaml").root()),
               Error);
  const Scene scene(true);
  Map map(0);
  EXPECT_THROW(seedMapFromOneFrame(map, scene.frame, {scene.images[0]}, scene.rig, SE3(), CrossCameraSeedingParams{}), Error);
  std::vector<cv::Mat> colour{cv::Mat(10, 10, CV_8UC3), cv::Mat(10, 10, CV_8UC3)};
  EXPECT_FALSE(seedMapFromOneFrame(map, scene.frame, colour, scene.rig, SE3(), CrossCameraSeedingParams{}).success);
}

}  // namespace
}  // namespace mvp
