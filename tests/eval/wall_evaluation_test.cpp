// The wall protocol on a small constructed scene with a known answer for every rule.
#include "eval/wall_evaluation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/eval/wall_test_support.hpp"

namespace mvp::eval {
namespace {

using test::detectedWall;
using test::face;
using test::groundTruthWall;
using test::pointsOn;

// Ground truth: A, B, C, D visible interior walls, E invisible, F a column, G visible but unsupported.
struct Scene {
  WallFace a = face({0, 0}, {10, 0}, {0, 1});
  WallFace b = face({0, 5}, {0, 15}, {1, 0});
  WallFace c = face({20, 0}, {20, 8}, {-1, 0});
  WallFace d = face({30, 0}, {40, 0}, {0, 1});
  WallFace e = face({0, 30}, {10, 30}, {0, -1});
  WallFace f = face({50, 50}, {50.4, 50}, {0, -1}, "column");
  WallFace g = face({60, 0}, {70, 0}, {0, 1});
  std::vector<Wall> ground_truth{groundTruthWall(a), groundTruthWall(b), groundTruthWall(c), groundTruthWall(d),
                                 groundTruthWall(e, false), groundTruthWall(f), groundTruthWall(g)};
  std::vector<Eigen::Vector3d> map;

  Scene() {
    for (const WallFace* w : {&a, &b, &c, &d, &e, &f}) {
      const auto points = pointsOn(*w, 30);
      map.insert(map.end(), points.begin(), points.end());
    }
    const auto few = pointsOn(g, 19);  // one short of the support threshold
    map.insert(map.end(), few.begin(), few.end());
  }
};

TEST(WallEvaluation, ReferenceSetIsVisibleSupportedNonColumnWalls) {
  const Scene s;
  const WallEvaluation e = evaluateWalls(s.ground_truth, {}, s.map, true);
  EXPECT_EQ(e.reference_walls, 4u);  // A, B, C, D
  EXPECT_EQ(e.in_reference, (std::vector<bool>{true, true, true, true, false, false, false}));
  EXPECT_EQ(e.detection.fn, 4u);
  EXPECT_EQ(e.detection.recall(), 0.0);
  ASSERT_EQ(e.missed.size(), 4u);
  EXPECT_EQ(e.missed[0].unconfirmed, 0u);
  // Without a map the support test is skipped: G joins.
  EXPECT_EQ(evaluateWalls(s.ground_truth, {}, {}, false).reference_walls, 5u);
}

TEST(WallEvaluation, DetectionAndMatchingCounts) {
  const Scene s;
  // Plan faces as plan processing might give them: renumbered and A's face split differently.
  const WallFace a_plan_part = face({0, 0}, {6, 0}, {0, 1});
  std::vector<Wall> detected{
      detectedWall(face({1, 0.1}, {9, 0.15}, {0, 1}), a_plan_part),      // 0: on A, correct match
      detectedWall(face({2, 0.2}, {5, 0.2}, {0, 1}), s.a),               // 1: A again, farther: duplicate
      detectedWall(face({0.2, 6}, {0.2, 14}, {1, 0}), s.c),              // 2: on B, wrong face: wrong match
      detectedWall(face({20.1, 1}, {20.1, 7}, {-1, 0}), std::nullopt),   // 3: on C, no match: missed
      detectedWall(face({100, 100}, {105, 100}, {0, 1}), s.d),           // 4: nowhere: FP, matched: wrong
      detectedWall(face({100, 110}, {105, 110}, {0, 1}), std::nullopt),  // 5: nowhere: FP, unmatched
      detectedWall(face({30, 0}, {40, 0}, {0, 1}), s.d, "tentative"),    // 6: tentative: not a detection
      detectedWall(face({1, 30}, {9, 30}, {0, -1}), s.e),                // 7: on invisible E: ignored, correct match
      detectedWall(face({50, 50.05}, {50.4, 50.05}, {0, -1}), std::nullopt),  // 8: on the column: FP
      detectedWall(face({2, 30.1}, {8, 30.1}, {0, -1}), s.a),            // 9: on E, ignored, matched to A: wrong
      detectedWall(face({3, 30}, {7, 30}, {0, -1}), std::nullopt),       // 10: on E, ignored, unmatched: not judged
  };
  const WallEvaluation e = evaluateWalls(s.ground_truth, detected, s.map, true);
  EXPECT_EQ(e.detection.tp, 3u);  // A, B, C
  EXPECT_EQ(e.detection.fp, 3u);  // 4, 5, 8
  EXPECT_EQ(e.detection.fn, 1u);  // D (only a tentative detection)
  ASSERT_EQ(e.missed.size(), 1u);
  EXPECT_EQ(e.missed[0].faces, std::vector<std::size_t>{3});
  EXPECT_DOUBLE_EQ(e.missed[0].length_m, 10.0);
  EXPECT_EQ(e.missed[0].unconfirmed, 1u);
  EXPECT_DOUBLE_EQ(e.detection.precision(), 0.5);
  EXPECT_DOUBLE_EQ(e.detection.recall(), 0.75);
  EXPECT_NEAR(e.detection.f1(), 0.6, 1e-12);

  EXPECT_EQ(e.detections[0].detection, DetectionStatus::kTruePositive);
  EXPECT_EQ(e.detections[1].detection, DetectionStatus::kDuplicate);
  EXPECT_EQ(e.detections[6].detection, DetectionStatus::kTentative);
  EXPECT_EQ(e.detections[7].detection, DetectionStatus::kIgnored);
  EXPECT_EQ(e.detections[8].detection, DetectionStatus::kFalsePositive);

  EXPECT_EQ(e.detections[0].match, MatchStatus::kCorrect);
  EXPECT_EQ(e.detections[2].match, MatchStatus::kWrong);
  EXPECT_EQ(e.detections[3].match, MatchStatus::kMissed);
  EXPECT_EQ(e.detections[4].match, MatchStatus::kWrong);
  EXPECT_EQ(e.detections[5].match, MatchStatus::kRightlyUnmatched);
  // An ignored wall's match still reached the back-end: judged on the wall it lies on.
  EXPECT_EQ(e.detections[7].match, MatchStatus::kCorrect);
  EXPECT_EQ(e.detections[9].match, MatchStatus::kWrong);
  EXPECT_EQ(e.detections[10].match, MatchStatus::kNotJudged);
  EXPECT_EQ(e.matching.tp, 2u);  // 0, 7
  EXPECT_EQ(e.matching.fp, 3u);  // 2, 4, 9
  EXPECT_EQ(e.matching.fn, 1u);  // 3
  EXPECT_NEAR(e.matching.precision(), 0.4, 1e-12);
  EXPECT_NEAR(e.matching.recall(), 2.0 / 3.0, 1e-12);
}

TEST(WallEvaluation, OffsetsFromTheGroundTruthFaceAndTheMatchedPlanFace) {
  const Scene s;
  const WallFace a_planned = face({0, -0.05}, {10, -0.05}, {0, 1});  // A as planned: 5 cm behind its build
  const std::vector<Wall> detected{
      detectedWall(face({1, 0.1}, {9, 0.14}, {0, 1}), a_planned),       // on A, in front by 0.12 m, turned
      detectedWall(face({0.2, 6}, {0.2, 14}, {1, 0}), std::nullopt),    // on B, unmatched
      detectedWall(face({100, 100}, {105, 100}, {0, 1}), std::nullopt),  // nowhere
      detectedWall(face({30, 0}, {40, 0}, {0, 1}), s.d, "tentative"),
  };
  const WallEvaluation e = evaluateWalls(s.ground_truth, detected, s.map, true);
  ASSERT_TRUE(e.detections[0].offset_m && e.detections[0].angle_deg);
  EXPECT_NEAR(*e.detections[0].offset_m, 0.12, 1e-12);
  EXPECT_NEAR(*e.detections[0].angle_deg, std::atan2(0.04, 8.0) * 180.0 / M_PI, 1e-9);
  ASSERT_TRUE(e.detections[0].plan_offset_m);
  EXPECT_NEAR(*e.detections[0].plan_offset_m, 0.17, 1e-12);
  // B's detection faces +x and lies 0.2 m in front of it; no plan face, so nothing against the plan.
  ASSERT_TRUE(e.detections[1].offset_m);
  EXPECT_NEAR(*e.detections[1].offset_m, 0.2, 1e-12);
  EXPECT_FALSE(e.detections[1].plan_offset_m);
  EXPECT_FALSE(e.detections[2].offset_m);  // on no wall
  EXPECT_FALSE(e.detections[3].offset_m);  // tentative: not a detection
  EXPECT_FALSE(e.detections[3].plan_offset_m);
}

TEST(WallEvaluation, TheBestFittingDetectionRepresentsTheWall) {
  const Scene s;
  // The closer detection carries the wall, so its (correct) match is the one judged.
  const std::vector<Wall> detected{detectedWall(face({1, 0.25}, {9, 0.25}, {0, 1}), std::nullopt),
                                   detectedWall(face({1, 0.02}, {9, 0.02}, {0, 1}), s.a)};
  const WallEvaluation e = evaluateWalls(s.ground_truth, detected, s.map, true);
  EXPECT_EQ(e.detections[0].detection, DetectionStatus::kDuplicate);
  EXPECT_EQ(e.detections[1].detection, DetectionStatus::kTruePositive);
  EXPECT_EQ(e.matching.tp, 1u);
  EXPECT_EQ(e.matching.fn, 0u);
}

TEST(WallEvaluation, CollinearFacesOfOneWallAreOneWall) {
  // An exterior wall with pilasters, as the plan outline splits it: faces alternately at y = 0 and at the
  // pilasters' fronts y = 0.2, touching along x. Then, 1 m on (a door), another wall on the same line;
  // and the far face of the first wall, 0.4 m behind it, facing away.
  const std::vector<Wall> ground_truth{groundTruthWall(face({0, 0}, {1.2, 0}, {0, 1})),
                                       groundTruthWall(face({1.2, 0.2}, {2.0, 0.2}, {0, 1})),
                                       groundTruthWall(face({2.0, 0}, {3.2, 0}, {0, 1})),
                                       groundTruthWall(face({3.2, 0.2}, {4.0, 0.2}, {0, 1})),
                                       groundTruthWall(face({4.0, 0}, {5.2, 0}, {0, 1})),
                                       groundTruthWall(face({6.2, 0}, {9, 0}, {0, 1})),
                                       groundTruthWall(face({0, -0.4}, {5.2, -0.4}, {0, -1}))};
  std::vector<Eigen::Vector3d> map;
  for (const Wall& w : ground_truth) {
    const auto points = pointsOn(w.face, 25);
    map.insert(map.end(), points.begin(), points.end());
  }
  // One detection along the whole pilastered wall: it lies on it, though on no single face by half.
  const std::vector<Wall> detected{detectedWall(face({0.1, 0.08}, {5.1, 0.08}, {0, 1}), ground_truth[2].face)};
  const WallEvaluation walls = evaluateWalls(ground_truth, detected, map, true);
  EXPECT_EQ(walls.reference_walls, 3u);  // the pilastered wall, the one after the door, the far face
  EXPECT_EQ(walls.reference_faces, 7u);
  EXPECT_EQ(walls.detection.tp, 1u);
  EXPECT_EQ(walls.detection.fp, 0u);
  EXPECT_EQ(walls.detection.fn, 2u);
  EXPECT_EQ(walls.matching.tp, 1u);  // its plan face is one of the wall's faces

  WallRules per_face;
  per_face.group_collinear_faces = false;
  const WallEvaluation faces = evaluateWalls(ground_truth, detected, map, true, per_face);
  EXPECT_EQ(faces.reference_walls, 7u);
  EXPECT_EQ(faces.detection.tp, 0u);
  EXPECT_EQ(faces.detection.fp, 1u);
}

TEST(WallEvaluation, ADetectionGoesToTheFaceOfAThinWallThatFacesItsWay) {
  // A 12 cm partition: its south face at y = 0 facing -y, its north face at y = 0.12 facing +y. The
  // detection was seen from the south but fitted 9 cm in, closer to the north face's line; its match is
  // the south face, which is right for the side it was seen from.
  const WallFace south = face({0, 0}, {6, 0}, {0, -1}), north = face({0, 0.12}, {6, 0.12}, {0, 1});
  const std::vector<Wall> ground_truth{groundTruthWall(south), groundTruthWall(north)};
  std::vector<Eigen::Vector3d> map = pointsOn(south, 30);
  const auto behind = pointsOn(north, 30);
  map.insert(map.end(), behind.begin(), behind.end());
  const std::vector<Wall> detected{detectedWall(face({0.2, 0.09}, {5.8, 0.09}, {0, -1}), south)};
  const WallEvaluation e = evaluateWalls(ground_truth, detected, map, true);
  EXPECT_EQ(e.detection.tp, 1u);
  EXPECT_EQ(e.matching.tp, 1u);
  EXPECT_EQ(e.matching.fp, 0u);
}

TEST(WallEvaluation, LiesOnThresholds) {
  const WallFace wall = face({0, 0}, {10, 0}, {0, 1});
  const WallRules rules;
  EXPECT_TRUE(liesOn(face({0, 0.29}, {10, 0.29}, {0, 1}), wall, rules));
  EXPECT_FALSE(liesOn(face({0, 0.31}, {10, 0.31}, {0, 1}), wall, rules));            // too far
  EXPECT_FALSE(liesOn(face({0, 0}, {1, std::tan(0.19)}, {0, 1}), wall, rules));  // 10.9 degrees
  EXPECT_TRUE(liesOn(face({0, 0}, {1, std::tan(0.17)}, {0, 1}), wall, rules));   // 9.7 degrees
  EXPECT_TRUE(liesOn(face({6, 0}, {14, 0}, {0, 1}), wall, rules));    // half of it on the wall
  EXPECT_FALSE(liesOn(face({7, 0}, {15, 0}, {0, 1}), wall, rules));   // 3/8 on the wall
  EXPECT_TRUE(liesOn(face({0, 0.1}, {10, 0.1}, {0, -1}), wall, rules));  // the other face: same wall
}

TEST(WallEvaluation, FacesCoincideByGeometryAndSide) {
  const WallFace f = face({0, 0}, {10, 0}, {0, 1});
  const WallRules rules;
  EXPECT_TRUE(facesCoincide(f, face({10, 0}, {3, 0.01}, {0, 1}), rules));   // reversed, re-split
  EXPECT_FALSE(facesCoincide(f, face({0, 0}, {10, 0}, {0, -1}), rules));    // the opposite side
  EXPECT_FALSE(facesCoincide(f, face({0, 0.2}, {10, 0.2}, {0, 1}), rules));  // a parallel face 20 cm off
  EXPECT_FALSE(facesCoincide(f, face({9, 0}, {20, 0}, {0, 1}), rules));     // collinear neighbour
}

}  // namespace
}  // namespace mvp::eval
