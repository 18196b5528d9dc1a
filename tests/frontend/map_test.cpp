#include "frontend/map/map.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "core/camera/kannala_brandt.hpp"
#include "core/error.hpp"
#include "frontend/map/atlas.hpp"

namespace mvp {
namespace {

Rig twoCameraRig() {
  Rig rig;
  for (int c = 0; c < 2; ++c) {
    RigCamera camera;
    camera.name = "cam" + std::to_string(c);
    camera.model = std::make_shared<KannalaBrandt>(640, 640, std::array<double, 4>{200, 200, 320, 320},
                                                   std::array<double, 4>{0, 0, 0, 0});
    camera.T_imu_cam = SE3(Eigen::AngleAxisd(c * std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix(),
                           Eigen::Vector3d(0, 0.02 * c, 0));
    rig.cameras.push_back(camera);
  }
  return rig;
}

// A keyframe at x = `x` with `n` keypoints per camera; keypoint k's descriptor is all bytes k (level 1).
KeyFrame keyFrameAt(double x, int n, std::optional<KeyFrameId> previous = std::nullopt) {
  KeyFrame kf;
  kf.T_world_imu = SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(x, 0, 0));
  kf.previous = previous;
  for (int c = 0; c < 2; ++c) {
    CameraFeatures f;
    f.camera = c;
    f.descriptors = cv::Mat(n, 32, CV_8UC1);
    for (int k = 0; k < n; ++k) {
      cv::KeyPoint kp(100.f + k, 100.f, 31.f);
      kp.octave = 1;
      f.keypoints.push_back(kp);
      f.bearings.push_back(Eigen::Vector3d::UnitZ());
      f.descriptors.row(k).setTo(cv::Scalar(k));
    }
    kf.cameras.push_back(f);
  }
  return kf;
}

TEST(Map, ObservationsStayConsistentOnBothSides) {
  const Rig rig = twoCameraRig();
  Map map;
  const KeyFrameId a = map.addKeyFrame(keyFrameAt(0.0, 5));
  const KeyFrameId b = map.addKeyFrame(keyFrameAt(1.0, 5, a));
  EXPECT_NE(a, b);
  const MapPointId p = map.addMapPoint(Eigen::Vector3d(0.5, 0, 4), {a, 0, 2}, rig);
  map.addObservation(p, {b, 0, 3});
  EXPECT_EQ(map.keyFrame(a).points[0][2], p);
  EXPECT_EQ(map.keyFrame(b).points[0][3], p);
  EXPECT_EQ(map.mapPoint(p).observations.size(), 2u);
  EXPECT_EQ(map.mapPoint(p).creatingCamera(), 0);
  // One keypoint observes one point, a point has one observation per image.
  EXPECT_THROW(map.addObservation(p, {b, 0, 4}), Error);
  EXPECT_THROW(map.addMapPoint(Eigen::Vector3d(1, 1, 1), {a, 0, 2}, rig), Error);
  EXPECT_THROW(map.addObservation(p, {b, 1, 99}), Error);
  EXPECT_THROW(map.addKeyFrame(keyFrameAt(0.0, 1, 12345)), Error);

  map.eraseObservation(p, {a, 0, 2});
  EXPECT_FALSE(map.keyFrame(a).points[0][2]);
  EXPECT_EQ(map.mapPoint(p).reference, (Observation{b, 0, 3}));  // the reference moves to a survivor
  map.eraseObservation(p, {b, 0, 3});
  EXPECT_FALSE(map.hasMapPoint(p));  // unobserved points go
}

TEST(Map, NormalDistancesAndLevelPrediction) {
  const Rig rig = twoCameraRig();
  Map map;
  const KeyFrameId a = map.addKeyFrame(keyFrameAt(0.0, 3));
  const KeyFrameId b = map.addKeyFrame(keyFrameAt(2.0, 3, a));
  const MapPointId p = map.addMapPoint(Eigen::Vector3d(1.0, 0, 4), {a, 0, 0}, rig);
  map.addObservation(p, {b, 0, 0});
  map.updateNormalAndDistances(p, rig);
  const MapPoint& point = map.mapPoint(p);
  EXPECT_NEAR(point.normal.x(), 0.0, 1e-9);  // the two viewing directions are mirror images
  EXPECT_NEAR(point.normal.norm(), 1.0, 1e-12);
  const double distance = std::hypot(1.0, 4.0);
  const ScalePyramid pyramid;
  EXPECT_NEAR(point.max_distance, distance * 1.2, 1e-9);  // created at level 1
  EXPECT_NEAR(point.min_distance, point.max_distance / pyramid.scale(7), 1e-9);
  EXPECT_EQ(point.predictLevel(distance * 1.01, pyramid), 1);
  EXPECT_EQ(point.predictLevel(point.max_distance, pyramid), 0);
  EXPECT_EQ(point.predictLevel(point.min_distance * 1.0001, pyramid), 7);
}

TEST(Map, DescriptorIsTheMedoidOfTheObservations) {
  const Rig rig = twoCameraRig();
  Map map;
  std::vector<KeyFrameId> kfs;
  for (int i = 0; i < 4; ++i) kfs.push_back(map.addKeyFrame(keyFrameAt(i, 8, i ? std::optional(kfs.back()) : std::nullopt)));
  // Bytes 0x00, 0x01, 0x03, 0x07 (0 to 3 bits set): the two middle ones are the medoids, the first of
  // them wins the tie.
  const MapPointId p = map.addMapPoint(Eigen::Vector3d(0, 0, 5), {kfs[0], 0, 0}, rig);
  map.addObservation(p, {kfs[1], 0, 1});
  map.addObservation(p, {kfs[2], 0, 3});
  map.addObservation(p, {kfs[3], 0, 7});
  map.updateDescriptor(p);
  EXPECT_EQ(map.mapPoint(p).descriptor.at<unsigned char>(0, 5), 1);
}

TEST(Map, FusionMovesObservationsAndErasingAKeyFrameUnlinksIt) {
  const Rig rig = twoCameraRig();
  Map map;
  const KeyFrameId a = map.addKeyFrame(keyFrameAt(0.0, 4));
  const KeyFrameId b = map.addKeyFrame(keyFrameAt(1.0, 4, a));
  const KeyFrameId c = map.addKeyFrame(keyFrameAt(2.0, 4, b));
  // The same structure mapped twice, by cam0 (a, b) and by cam1 (b, c).
  const MapPointId front = map.addMapPoint(Eigen::Vector3d(1, 0, 3), {a, 0, 0}, rig);
  map.addObservation(front, {b, 0, 0});
  const MapPointId back = map.addMapPoint(Eigen::Vector3d(1, 0, 3.01), {b, 1, 1}, rig);
  map.addObservation(back, {c, 1, 1});
  map.replaceMapPoint(back, front, rig);
  EXPECT_FALSE(map.hasMapPoint(back));
  EXPECT_EQ(map.mapPoint(front).observations.size(), 4u);
  EXPECT_EQ(map.keyFrame(c).points[1][1], front);

  map.eraseKeyFrame(b);
  EXPECT_FALSE(map.hasKeyFrame(b));
  EXPECT_EQ(map.mapPoint(front).observations.size(), 2u);
  EXPECT_EQ(map.keyFrame(c).previous, a);  // the inertial chain skips the erased keyframe
}

TEST(Map, CovisibleKeyFramesAreOrderedBySharedPoints) {
  const Rig rig = twoCameraRig();
  Map map;
  const KeyFrameId a = map.addKeyFrame(keyFrameAt(0.0, 6));
  const KeyFrameId b = map.addKeyFrame(keyFrameAt(1.0, 6, a));
  const KeyFrameId c = map.addKeyFrame(keyFrameAt(2.0, 6, b));
  map.addKeyFrame(keyFrameAt(3.0, 6, c));  // shares nothing
  // a-b share three points (one seen by both cameras of b: counted once), a-c one.
  for (int k = 0; k < 3; ++k) {
    const MapPointId p = map.addMapPoint(Eigen::Vector3d(k, 0, 5), {a, 0, k}, rig);
    map.addObservation(p, {b, 0, k});
    if (k == 0) map.addObservation(p, {b, 1, 0});
    if (k == 2) map.addObservation(p, {c, 0, 2});
  }
  using Shared = std::vector<std::pair<KeyFrameId, int>>;
  EXPECT_EQ(map.covisibleKeyFrames(a), (Shared{{b, 3}, {c, 1}}));
  EXPECT_EQ(map.covisibleKeyFrames(a, 2), (Shared{{b, 3}}));
  EXPECT_EQ(map.covisibleKeyFrames(c), (Shared{{a, 1}, {b, 1}}));
}

TEST(Atlas, NewMapsBecomeActiveAndIdsStayUniqueAcrossMaps) {
  Atlas atlas;
  EXPECT_THROW(atlas.activeMap(), Error);
  Map& first = atlas.createMap();
  const KeyFrameId k0 = first.addKeyFrame(keyFrameAt(0, 1));
  Map& second = atlas.createMap();
  const KeyFrameId k1 = second.addKeyFrame(keyFrameAt(0, 1));
  EXPECT_NE(k0, k1);
  EXPECT_EQ(atlas.mapCount(), 2u);
  EXPECT_EQ(&atlas.activeMap(), &second);
  atlas.setActiveMap(first.id());
  EXPECT_EQ(&atlas.activeMap(), &first);
  EXPECT_EQ(atlas.mapIds(), (std::vector<MapId>{first.id(), second.id()}));
  EXPECT_THROW(atlas.map(99), Error);
}

TEST(Atlas, AMergedMapMovesIntoTheOtherWithItsIdsAndIsErased) {
  const Rig rig = twoCameraRig();
  Atlas atlas;
  Map& old = atlas.createMap();
  const KeyFrameId a = old.addKeyFrame(keyFrameAt(0, 3));
  const MapPointId p = old.addMapPoint(Eigen::Vector3d(0, 0, 4), {a, 0, 0}, rig);
  Map& fresh = atlas.createMap();
  const KeyFrameId b = fresh.addKeyFrame(keyFrameAt(5, 3));
  const KeyFrameId c = fresh.addKeyFrame(keyFrameAt(6, 3, b));
  const MapPointId q = fresh.addMapPoint(Eigen::Vector3d(5, 0, 4), {b, 1, 2}, rig);
  fresh.addObservation(q, {c, 1, 1});
  const MapId fresh_id = fresh.id();
  EXPECT_THROW(atlas.eraseMap(fresh_id), Error);  // the active map
  old.absorb(fresh);
  EXPECT_TRUE(fresh.keyFrames().empty());
  EXPECT_TRUE(fresh.mapPoints().empty());
  EXPECT_EQ(old.keyFrames().size(), 3u);
  EXPECT_EQ(old.keyFrame(c).previous, b);
  EXPECT_EQ(old.keyFrame(c).points[1][1], q);
  EXPECT_EQ(old.mapPoint(q).observations.size(), 2u);
  EXPECT_TRUE(old.hasMapPoint(p));
  atlas.setActiveMap(old.id());
  atlas.eraseMap(fresh_id);
  EXPECT_EQ(atlas.mapIds(), (std::vector<MapId>{old.id()}));
  // The new keyframes link to no keyframe of the old map: each segment keeps its own chain.
  EXPECT_FALSE(old.keyFrame(b).previous.has_value());
}

TEST(Map, AbsorbRefusesAnIdItHoldsAlready) {
  Map one(0), other(1);  // two IdSources: both hand out keyframe 0
  one.addKeyFrame(keyFrameAt(0, 1));
  other.addKeyFrame(keyFrameAt(1, 1));
  EXPECT_THROW(one.absorb(other), Error);
  EXPECT_EQ(other.keyFrames().size(), 1u);  // nothing moved
}

}  // namespace
}  // namespace mvp
