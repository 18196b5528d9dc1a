#include "frontend/loop/loop_detector.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <optional>

#include "core/error.hpp"
#include "core/geometry/pose4dof.hpp"
#include "core/geometry/so3.hpp"
#include "tests/frontend/synthetic_views.hpp"

namespace mvp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// One place visited twice: keyframes 0 and 1 map it at t = 0 and 0.5 s; keyframes 2 and 3 come back at
// t = 29.5 and 30 s with 2 deg and 0.4 m of drift, and map it again as new points (the old ones were not
// found: no shared points, so the two visits are not covisible). As two maps, the second visit is in
// `second`, a map of its own whose frame is `drift` from the first's.
struct RevisitedPlace {
  Rig rig = test::syntheticRig();
  std::shared_ptr<IdSource> id_source = std::make_shared<IdSource>();
  Map map{0, id_source};
  Map second{1, id_source};
  std::vector<Eigen::Vector3d> points;
  std::vector<cv::Mat> descriptors;
  std::vector<KeyFrameId> ids;
  std::vector<SE3> truth;
  SE3 drift = SE3(rotationFromYaw(2 * kDeg), Eigen::Vector3d(0.3, -0.25, 0.0));
  std::mt19937 rng{11};
  test::ViewOptions options;

  explicit RevisitedPlace(std::optional<SE3> second_map_frame = std::nullopt) {
    const bool two_maps = second_map_frame.has_value();
    if (two_maps) drift = *second_map_frame;
    options.max_level = 0;
    const SE3 place(so3::exp(Eigen::Vector3d(0.0, 0.0, 0.3)), Eigen::Vector3d(2.0, 1.0, 1.3));
    std::uniform_real_distribution<double> inc(0.0, 90 * kDeg), az(-std::numbers::pi, std::numbers::pi), depth(2.0, 8.0);
    for (int c = 0; c < 2; ++c) {
      for (int i = 0; i < 250; ++i) {
        points.push_back(test::pointInView(rig, c, place, inc(rng), az(rng), depth(rng)));
        descriptors.emplace_back(1, 32, CV_8UC1);
        test::randomDescriptor(rng, descriptors.back().ptr<unsigned char>());
      }
    }
    const double times[] = {0.0, 0.5, 29.5, 30.0};
    const Eigen::Vector3d offsets[] = {{0, 0, 0}, {0.3, 0, 0}, {0.1, 0.2, 0}, {0.2, 0.3, 0}};
    std::map<int, MapPointId> first_visit, second_visit;
    for (int k = 0; k < 4; ++k) {
      truth.push_back(SE3(place.rotation(), place.translation() + offsets[k]));
      const bool revisit = k >= 2;
      KeyFrame kf;
      kf.t = times[k];
      kf.T_world_imu = revisit ? drift * truth[k] : truth[k];
      Map& into = revisit && two_maps ? second : map;
      if (!ids.empty() && into.hasKeyFrame(ids.back())) kf.previous = ids.back();
      std::vector<std::vector<int>> seen;
      for (int c = 0; c < 2; ++c) {
        test::SyntheticCameraView view = test::observe(rig, c, truth[k], points, descriptors, rng, options);
        kf.cameras.push_back(view.features);
        seen.push_back(view.truth);
      }
      const KeyFrameId id = into.addKeyFrame(kf);
      ids.push_back(id);
      std::map<int, MapPointId>& visit = revisit ? second_visit : first_visit;
      for (int c = 0; c < 2; ++c) {
        for (std::size_t i = 0; i < seen[c].size(); ++i) {
          const int j = seen[c][i];
          if (j < 0) continue;
          const Observation o{id, c, static_cast<int>(i)};
          const auto it = visit.find(j);
          if (it == visit.end()) {
            visit[j] = into.addMapPoint(revisit ? drift * points[j] : points[j], o, rig);
          } else if (into.mapPoint(it->second).observations.back().keyframe != id) {
            into.addObservation(it->second, o);
          }
        }
      }
    }
  }

  std::shared_ptr<const OrbVocabulary> vocabulary() const {
    std::vector<cv::Mat> images;
    for (const Map* m : {&map, &second}) {
      for (const auto& [id, kf] : m->keyFrames()) {
        for (const CameraFeatures& c : kf.cameras) images.push_back(c.descriptors);
      }
    }
    return std::make_shared<const OrbVocabulary>(OrbVocabulary::train(images, {8, 3, 10, 1}));
  }
};

LoopDetectionParams immediate() {
  LoopDetectionParams p;
  p.consistent_queries = 1;
  return p;
}

// The revisit's last view again half a second later, as the keyframe after it, known to `detector`.
KeyFrameId addTheRevisitHalfASecondLater(RevisitedPlace& s, LoopDetector& detector) {
  KeyFrame after = s.map.keyFrame(s.ids[3]);
  after.t = 30.5;
  after.previous = s.ids[3];
  after.points.clear();
  const KeyFrameId id = s.map.addKeyFrame(after);
  detector.add(s.map.keyFrame(id));
  return id;
}

TEST(LoopDetector, FindsTheRevisitAndWhereTheKeyFrameIsByTheOldMap) {
  RevisitedPlace s;
  LoopDetector detector(s.vocabulary(), immediate());
  for (const KeyFrameId id : s.ids) detector.add(s.map.keyFrame(id));
  const std::optional<DetectedLoop> loop = detector.detect(s.map, s.ids[3], {}, s.rig, {});
  ASSERT_TRUE(loop) << "candidates " << detector.counts().candidates << ", refused " << detector.counts().refused_geometry
                    << " / " << detector.counts().refused_consistency;
  EXPECT_TRUE(loop->loop == s.ids[0] || loop->loop == s.ids[1]);
  EXPECT_EQ(loop->loop_map, s.map.id());
  EXPECT_GE(loop->inliers, 40u);
  // By the old map the keyframe is at its true place, 0.4 m and 2 deg from where the drift put it.
  EXPECT_LT((loop->T_world_current_by_loop.translation() - s.truth[3].translation()).norm(), 0.02);
  EXPECT_LT(std::abs(wrapAngle(Pose4Dof::fromSE3(loop->T_world_current_by_loop * s.truth[3].inverse()).yaw)) / kDeg, 0.2);
}

TEST(LoopDetector, WaitsForConsistentQueries) {
  RevisitedPlace s;
  LoopDetectionParams params;
  params.consistent_queries = 2;
  LoopDetector detector(s.vocabulary(), params);
  for (const KeyFrameId id : s.ids) detector.add(s.map.keyFrame(id));
  EXPECT_FALSE(detector.detect(s.map, s.ids[3], {}, s.rig, {}));
  EXPECT_EQ(detector.counts().verifications, 0u);
  EXPECT_TRUE(detector.detect(s.map, s.ids[3], {}, s.rig, {}));
}

// The keyframe before the revisit finds no pose (its features gone): the revisit waits, and the keyframe
// after it confirms the place directly, without a query of its own (in a map it is covisible with the
// place by then, which is then no candidate).
TEST(LoopDetector, TheKeyFrameAfterConfirmsWhatTheOneBeforeCouldNot) {
  RevisitedPlace s;
  for (CameraFeatures& camera : s.map.keyFrame(s.ids[2]).cameras) camera = CameraFeatures{};
  LoopDetector detector(s.vocabulary(), immediate());
  for (const KeyFrameId id : s.ids) detector.add(s.map.keyFrame(id));
  EXPECT_FALSE(detector.detect(s.map, s.ids[3], {}, s.rig, {}));
  EXPECT_GE(detector.counts().refused_consistency, 1u);
  const std::size_t verifications = detector.counts().verifications;
  const KeyFrameId id = addTheRevisitHalfASecondLater(s, detector);
  const std::optional<DetectedLoop> loop = detector.detect(s.map, id, {}, s.rig, {});
  ASSERT_TRUE(loop);
  EXPECT_EQ(detector.counts().verifications, verifications) << "confirmed as the waiting place, not a candidate";
  EXPECT_EQ(loop->current, id);
  EXPECT_TRUE(loop->loop == s.ids[0] || loop->loop == s.ids[1]);
  EXPECT_LT((loop->T_world_current_by_loop.translation() - s.truth[3].translation()).norm(), 0.02);
  EXPECT_EQ(detector.counts().verified, 1u);
}

// Local mapping culls a keyframe of the waiting place before the keyframe after confirms it: the loop
// ends at a keyframe the map still has (either may have been the candidate, so both are culled in turn).
TEST(LoopDetector, AConfirmedPlaceEndsAtAKeyFrameTheMapStillHas) {
  for (const int culled : {0, 1}) {
    RevisitedPlace s;
    for (CameraFeatures& camera : s.map.keyFrame(s.ids[2]).cameras) camera = CameraFeatures{};
    LoopDetector detector(s.vocabulary(), immediate());
    for (const KeyFrameId id : s.ids) detector.add(s.map.keyFrame(id));
    EXPECT_FALSE(detector.detect(s.map, s.ids[3], {}, s.rig, {}));
    const KeyFrameId id = addTheRevisitHalfASecondLater(s, detector);
    s.map.eraseKeyFrame(s.ids[culled]);
    const std::optional<DetectedLoop> loop = detector.detect(s.map, id, {}, s.rig, {});
    ASSERT_TRUE(loop) << "culled keyframe " << culled;
    EXPECT_EQ(loop->loop, s.ids[1 - culled]);
    EXPECT_TRUE(s.map.hasKeyFrame(loop->loop));
    EXPECT_LT((loop->T_world_current_by_loop.translation() - s.truth[3].translation()).norm(), 0.02);
  }
}

TEST(LoopDetector, LeavesRecentKeyFramesAndImplausibleDifferencesAlone) {
  RevisitedPlace s;
  LoopDetectionParams recent = immediate();
  recent.min_age_s = 60.0;  // the first visit is only 30 s old
  LoopDetector patient(s.vocabulary(), recent);
  for (const KeyFrameId id : s.ids) patient.add(s.map.keyFrame(id));
  EXPECT_FALSE(patient.detect(s.map, s.ids[3], {}, s.rig, {}));
  EXPECT_EQ(patient.counts().candidates, 0u);

  LoopDetectionParams strict = immediate();
  strict.max_yaw_deg = 1.0;  // the 2 deg of drift is more than this allows
  LoopDetector doubtful(s.vocabulary(), strict);
  for (const KeyFrameId id : s.ids) doubtful.add(s.map.keyFrame(id));
  EXPECT_FALSE(doubtful.detect(s.map, s.ids[3], {}, s.rig, {}));
  EXPECT_GT(doubtful.counts().refused_geometry, 0u);
}

// By the drifted map the revisit is 0.2-0.6 m from the first visit's keyframes: within a radius of 1 m it is
// found, within 5 cm none is even a candidate; the radius does not apply to an earlier map's places.
TEST(LoopDetector, LooksForTheRevisitNearWhereTheMapPutsTheKeyFrame) {
  RevisitedPlace s;
  LoopDetectionParams near = immediate();
  near.search_radius_m = 1.0;
  LoopDetector found(s.vocabulary(), near);
  for (const KeyFrameId id : s.ids) found.add(s.map.keyFrame(id));
  EXPECT_TRUE(found.detect(s.map, s.ids[3], {}, s.rig, {}));

  LoopDetectionParams tight = immediate();
  tight.search_radius_m = 0.05;
  LoopDetector missed(s.vocabulary(), tight);
  for (const KeyFrameId id : s.ids) missed.add(s.map.keyFrame(id));
  EXPECT_FALSE(missed.detect(s.map, s.ids[3], {}, s.rig, {}));
  EXPECT_EQ(missed.counts().candidates, 0u);

  RevisitedPlace apart(SE3(rotationFromYaw(70 * kDeg), Eigen::Vector3d(6.0, -4.0, 0.2)));
  tight.min_age_s = 60.0;
  LoopDetector merging(apart.vocabulary(), tight);
  for (const Map* m : {&apart.map, &apart.second}) {
    for (const auto& [id, kf] : m->keyFrames()) merging.add(kf);
  }
  EXPECT_TRUE(merging.detect(apart.second, apart.ids[3], {&apart.map}, apart.rig, {}));
}

// Map merging through place recognition: the second visit, a map of its own 70 deg and 7 m away from the
// first's frame (past every bound a loop within one map has) and only 30 s later in its own clock's
// terms, finds the first map's place, and where it is in that map's frame.
TEST(LoopDetector, FindsAnEarlierMapsPlaceAndWhereTheKeyFrameIsInItsFrame) {
  RevisitedPlace s(SE3(rotationFromYaw(70 * kDeg), Eigen::Vector3d(6.0, -4.0, 0.2)));
  LoopDetectionParams params = immediate();
  params.min_age_s = 60.0;  // applies within a map only
  LoopDetector detector(s.vocabulary(), params);
  for (const Map* m : {&s.map, &s.second}) {
    for (const auto& [id, kf] : m->keyFrames()) detector.add(kf);
  }
  EXPECT_FALSE(detector.detect(s.second, s.ids[3], {}, s.rig, {})) << "the first map is not searched";
  const std::optional<DetectedLoop> found = detector.detect(s.second, s.ids[3], {&s.map}, s.rig, {});
  ASSERT_TRUE(found) << "candidates " << detector.counts().candidates << ", refused "
                     << detector.counts().refused_geometry << " / " << detector.counts().refused_consistency;
  EXPECT_EQ(found->loop_map, s.map.id());
  EXPECT_TRUE(found->loop == s.ids[0] || found->loop == s.ids[1]);
  EXPECT_LT((found->T_world_current_by_loop.translation() - s.truth[3].translation()).norm(), 0.02);
  EXPECT_LT(std::abs(wrapAngle(Pose4Dof::fromSE3(found->T_world_current_by_loop * s.truth[3].inverse()).yaw)) / kDeg, 0.2);
}

TEST(LoopDetector, RefusesAnEarlierMapsPlaceThatWouldTiltTheMap) {
  // 5.7 deg of roll between the two maps' frames: one of them is not gravity-aligned.
  RevisitedPlace s(SE3(so3::exp(Eigen::Vector3d(0.1, 0.0, 0.0)) * rotationFromYaw(70 * kDeg), Eigen::Vector3d(6.0, -4.0, 0.2)));
  const LoopDetectionParams params = immediate();
  LoopDetector detector(s.vocabulary(), params);
  for (const Map* m : {&s.map, &s.second}) {
    for (const auto& [id, kf] : m->keyFrames()) detector.add(kf);
  }
  EXPECT_FALSE(detector.detect(s.second, s.ids[3], {&s.map}, s.rig, {}));
  EXPECT_GT(detector.counts().refused_geometry, 0u);
}

TEST(LoopDetectionParams, ReadsAndChecksKeys) {
  const LoopDetectionParams p = LoopDetectionParams::fromConfig(
      Config::fromString("{min_age_s: 5, consistent_queries: 2, search_radius_m: 0, verification: {min_matches: 20}}", "t")
          .root());
  EXPECT_EQ(p.min_age_s, 5.0);
  EXPECT_EQ(p.search_radius_m, 0.0);
  EXPECT_EQ(p.consistent_queries, 2);
  EXPECT_EQ(p.verification.min_matches, 20);
  EXPECT_THROW(LoopDetectionParams::fromConfig(Config::fromString("{consistent_queries: 0}", "t").root()), Error);
  EXPECT_THROW(LoopDetectionParams::fromConfig(Config::fromString("{search_radius_m: -1}", "t").root()), Error);
}

}  // namespace
}  // namespace mvp
