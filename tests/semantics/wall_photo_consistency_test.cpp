#include "semantics/wall_photo_consistency.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/camera/kannala_brandt.hpp"

namespace mvp {
namespace {

// A textured wall y = 3 from x = -2 to 3, 2.5 m high, with a door (x 0.2-1.2, up to 2.1 m) through
// which a second textured wall at y = 6 shows; two cameras at y = 0, 0.5 m apart, look at it.
constexpr double kWallY = 3.0, kFarY = 6.0;
bool inDoor(double x, double z) { return x > 0.2 && x < 1.2 && z < 2.1; }

// Value noise on a 6 cm lattice, different per surface: fine texture that decorrelates under parallax.
double lattice(int i, int j, int surface) {
  std::uint32_t h = static_cast<std::uint32_t>(i) * 73856093u ^ static_cast<std::uint32_t>(j) * 19349663u ^
                    static_cast<std::uint32_t>(surface) * 83492791u;
  h ^= h >> 13, h *= 0x5bd1e995u, h ^= h >> 15;
  return static_cast<double>(h % 1000u) / 1000.0;
}
double texture(double u, double v, int surface) {
  const double cell = 0.06;
  const double fu = u / cell, fv = v / cell;
  const int i = static_cast<int>(std::floor(fu)), j = static_cast<int>(std::floor(fv));
  const double a = fu - i, b = fv - j;
  return (1 - a) * (1 - b) * lattice(i, j, surface) + a * (1 - b) * lattice(i + 1, j, surface) +
         (1 - a) * b * lattice(i, j + 1, surface) + a * b * lattice(i + 1, j + 1, surface);
}

const Eigen::Matrix3d kLookAlongY = (Eigen::Matrix3d() << 1, 0, 0, 0, 0, 1, 0, -1, 0).finished();

std::shared_ptr<const CameraModel> camera() {
  return std::make_shared<KannalaBrandt>(400, 400, std::array<double, 4>{120, 120, 200, 200}, std::array<double, 4>{0, 0, 0, 0});
}

// The scene seen by `model` from body pose `T_world_body` (camera = body), contrast 0-1.
cv::Mat render(const CameraModel& model, const SE3& T_world_body, double contrast) {
  cv::Mat image(model.height(), model.width(), CV_8U, cv::Scalar(128));
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      Eigen::Vector3d bearing;
      if (!model.unproject({x, y}, &bearing)) continue;
      const Eigen::Vector3d d = T_world_body.rotation() * bearing, c = T_world_body.translation();
      if (d.y() <= 1e-6) continue;
      Eigen::Vector3d hit = c + (kWallY - c.y()) / d.y() * d;
      int surface = 1;
      if (hit.x() < -2 || hit.x() > 3 || hit.z() < 0 || hit.z() > 2.5 || inDoor(hit.x(), hit.z())) {
        hit = c + (kFarY - c.y()) / d.y() * d;
        surface = 2;
      }
      image.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(128 + contrast * 100 * (texture(hit.x(), hit.z(), surface) - 0.5));
    }
  }
  return image;
}

// A keyframe at (x, 0, 1.3) looking at the wall; it matched points on the plane y = `seen_y`.
PhotoView viewFrom(std::uint64_t keyframe, double x, double seen_y, const WallPhotoParams& params, double contrast = 1.0) {
  const SE3 T_world_body(kLookAlongY, Eigen::Vector3d(x, 0, 1.3));
  const auto model = camera();
  PhotoView view{keyframe, T_world_body, {{model, SE3(), {}, photoImage(render(*model, T_world_body, contrast), params)}}, {}};
  for (double px = -1.8; px < 2.9; px += 0.25) {
    if (!inDoor(px, 1.0)) view.sight_lines.push_back({T_world_body.translation(), {px, seen_y, 1.0}});
  }
  return view;
}

FittedWall wallAt(double y) {
  FittedWall wall;
  wall.plane = VerticalPlane::throughPoint({0, -1, 0}, {0, y, 0});
  wall.p0 = {-2, y};
  wall.p1 = {3, y};
  wall.z_min = 0.0;
  wall.z_max = 2.5;
  return wall;
}

TEST(WallPhotoConsistency, TheWallIsConsistentAndTheDoorIsNot) {
  const WallPhotoParams params;
  const WallOcclusionParams occlusion;
  const PhotoView left = viewFrom(1, -0.25, kWallY, params), right = viewFrom(2, 0.25, kWallY, params);
  const FittedWall wall = wallAt(kWallY);
  const std::vector<const PhotoView*> partners = photoPartners(wall, left, {&left, &right}, params, occlusion);
  ASSERT_EQ(partners.size(), 1u);  // itself is no partner
  const std::string stretches = photoStretches(wall, left, partners, params, occlusion);
  ASSERT_EQ(stretches.size(), 20u);
  // Stretch i covers x from -2 + 0.25 i: the door's (0.2-1.2) are 9-11, the wall's the rest but 8 and 12.
  EXPECT_EQ(stretches.substr(9, 3), "xxx") << stretches;
  EXPECT_EQ(std::count(stretches.begin(), stretches.begin() + 8, 'c'), 8) << stretches;
  EXPECT_EQ(std::count(stretches.begin() + 13, stretches.end(), 'c'), 7) << stretches;
}

TEST(WallPhotoConsistency, APlaneInFrontOfTheWallIsInconsistentAndDropped) {
  const WallPhotoParams params;
  const WallOcclusionParams occlusion;
  const double y = kWallY - 0.6;  // points smeared 0.6 m towards the cameras
  const PhotoView left = viewFrom(1, -0.25, y, params), right = viewFrom(2, 0.25, y, params);
  FittedWall plane = wallAt(y);
  const std::string stretches = photoStretches(plane, left, {&right}, params, occlusion);
  ASSERT_FALSE(stretches.empty());
  EXPECT_GT(std::count(stretches.begin(), stretches.end(), 'x'), 15) << stretches;
  std::vector<Eigen::Vector3d> points;
  for (double x = -1.9; x < 3; x += 0.2) points.push_back({x, y, 1.0});
  for (std::size_t i = 0; i < points.size(); ++i) plane.inliers.push_back(i);
  EXPECT_TRUE(cutAtInconsistentStretches(plane, stretches, points, WallFitParams{}, params).empty());
}

TEST(WallPhotoConsistency, NoTextureOrNoPartnerIsNoEvidence) {
  const WallPhotoParams params;
  const WallOcclusionParams occlusion;
  const PhotoView left = viewFrom(1, -0.25, kWallY, params, 0.0), right = viewFrom(2, 0.25, kWallY, params, 0.0);
  const FittedWall wall = wallAt(kWallY);
  EXPECT_EQ(photoStretches(wall, left, {&right}, params, occlusion), std::string(20, '.'));
  EXPECT_TRUE(photoStretches(wall, left, {}, params, occlusion).empty());
  // A partner 0.1 m away shows too little parallax to judge anything, and one that saw nothing on the
  // wall (no sight line ends on it) is not taken.
  const PhotoView near = viewFrom(3, -0.15, kWallY, params), blind = viewFrom(4, 0.5, kFarY, params);
  EXPECT_TRUE(photoPartners(wall, left, {&near, &blind}, params, occlusion).empty());
}

TEST(WallPhotoConsistency, AFitIsCutAtADoorAndItsPiecesKeepTheirInliers) {
  const WallPhotoParams params;
  WallFitParams fit;
  FittedWall wall = wallAt(kWallY);
  std::vector<Eigen::Vector3d> points;
  for (double x = -1.95; x < 3; x += 0.1) {
    if (x < 0.2 || x > 1.2) points.push_back({x, kWallY, 1.0});
  }
  for (std::size_t i = 0; i < points.size(); ++i) wall.inliers.push_back(i);
  // Along the plane's direction (-n_y, n_x) = (1, 0) from x = -2: the door's stretches 9-11 are off it.
  const std::string stretches = "cccccccc.xxx.ccccccc";
  const std::vector<FittedWall> pieces = cutAtInconsistentStretches(wall, stretches, points, fit, params);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_NEAR(std::min(pieces[0].p0.x(), pieces[0].p1.x()), -1.95, 1e-9);
  EXPECT_LT(std::max(pieces[0].p0.x(), pieces[0].p1.x()), 0.25);
  EXPECT_GT(std::min(pieces[1].p0.x(), pieces[1].p1.x()), 1.2);
  EXPECT_EQ(pieces[0].inliers.size() + pieces[1].inliers.size(), points.size());
  // One short inconsistent stretch (a column in front of the wall) cuts nothing.
  EXPECT_EQ(cutAtInconsistentStretches(wall, "ccccccccccxccccccccc", points, fit, params).size(), 1u);
  // A piece too short for a wall is dropped: cut 1-1.75 m from the wall's end, the 0.9 m before it goes.
  const std::vector<FittedWall> one = cutAtInconsistentStretches(wall, "cc..xxx.cccccccccccc", points, fit, params);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_GT(std::min(one[0].p0.x(), one[0].p1.x()), -0.25);
}

TEST(WallPhotoConsistency, InconsistentStretchesBecomeCrossingSightLines) {
  WallPhotoParams params;
  params.tracked_votes = 3;
  const FittedWall wall = wallAt(kWallY);
  const SightLineTally votes = photoVotes(wall.plane, wall.p0, wall.p1, "cc.x", params);
  EXPECT_TRUE(votes.ending.empty());  // the images open stretches, they never close one
  ASSERT_EQ(votes.through.size(), 3u);
  EXPECT_NEAR(votes.through.front().x(), -2 + 3.5 * 0.25, 1e-9);  // the centre of stretch 3
  EXPECT_NEAR(votes.through.front().y(), kWallY, 1e-9);
}

}  // namespace
}  // namespace mvp
