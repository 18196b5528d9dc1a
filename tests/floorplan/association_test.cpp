#include "floorplan/association.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mvp {
namespace {

WallFace face(int id, WallClass c, Eigen::Vector2d p0, Eigen::Vector2d p1, Eigen::Vector2d n) {
  WallFace f;
  f.id = id, f.wall_class = c, f.p0 = p0, f.p1 = p1, f.normal = n.normalized();
  return f;
}

DetectedWall wall(Eigen::Vector2d p0, Eigen::Vector2d p1, Eigen::Vector2d n) {
  DetectedWall w;
  w.p0 = p0, w.p1 = p1, w.normal = n.normalized();
  return w;
}

TEST(WallAssociator, GateRampsWithDriftAndIsCappedPerClass) {
  const WallAssociator a(AssociationParams{}, {});
  EXPECT_DOUBLE_EQ(a.gate(WallClass::Interior, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(a.gate(WallClass::Interior, 10.0), 2.0);
  EXPECT_DOUBLE_EQ(a.gate(WallClass::Interior, 100.0), 2.5);
  EXPECT_DOUBLE_EQ(a.gate(WallClass::Exterior, 100.0), 5.0);
  EXPECT_DOUBLE_EQ(a.saturationBlend(10.0), 0.0);
  EXPECT_DOUBLE_EQ(a.saturationBlend(27.5), 0.5);
  EXPECT_DOUBLE_EQ(a.saturationBlend(50.0), 1.0);
}

TEST(WallAssociator, ScoreTermsFollowThePaper) {
  const WallAssociator a(AssociationParams{}, {face(0, WallClass::Exterior, {0, 0}, {4, 0}, {0, 1})});
  // Detected wall 1.5 m off the face, half of it beyond the face's end, turned by 0.1 rad.
  DetectedWall w = wall({3, 1.5}, {5, 1.5}, {std::sin(0.1), std::cos(0.1)});
  const AssociationCandidate low_drift = a.evaluate(w, 0, 0.0);
  EXPECT_NEAR(low_drift.delta_theta, 0.1, 1e-9);
  EXPECT_NEAR(low_drift.delta_d, 1.5, 1e-9);
  EXPECT_NEAR(low_drift.overlap, 0.5, 1e-9);
  EXPECT_NEAR(low_drift.score, 6 * 0.1 + 1.5 + 0.5, 1e-9);
  // Beyond l_max the distance saturates at d_sat = 1 m.
  EXPECT_NEAR(a.evaluate(w, 0, 50.0).delta_d_effective, 1.0, 1e-9);
  EXPECT_NEAR(a.evaluate(w, 0, 27.5).delta_d_effective, 1.25, 1e-9);
}

TEST(WallAssociator, OppositeFacingFaceIsPenalizedNotAligned) {
  // A 20 cm wall: its two faces, one facing the camera (+y) and its back face.
  const WallAssociator a(AssociationParams{}, {face(0, WallClass::Interior, {0, 0.2}, {4, 0.2}, {0, 1}),
                                               face(1, WallClass::Interior, {4, 0}, {0, 0}, {0, -1})});
  const AssociationResult r = a.associate(wall({1, 0.1}, {3, 0.1}, {0, 1}), 0.0);  // between the faces
  ASSERT_TRUE(r.accepted());
  EXPECT_EQ(*r.face_index, 0u);
  EXPECT_NEAR(r.candidates.back().delta_theta, M_PI, 1e-9);
}

TEST(WallAssociator, AWallAtThePartitionsFarFaceIsRefusedWhenAsked) {
  // A 32 cm partition drawn with faces at y = 0.32 (+y) and y = 0 (-y). Seen from +y with the near face
  // unbuilt, the camera sees the back of the far one: a +y wall at y = 0.02.
  const std::vector<WallFace> faces{face(0, WallClass::Interior, {0, 0.32}, {4, 0.32}, {0, 1}),
                                    face(1, WallClass::Interior, {4, 0}, {0, 0}, {0, -1})};
  const DetectedWall behind = wall({1, 0.02}, {3, 0.02}, {0, 1});
  const DetectedWall drifted = wall({1, 0.25}, {3, 0.25}, {0, 1});  // the near face, 7 cm of drift
  EXPECT_TRUE(WallAssociator(AssociationParams{}, faces).associate(behind, 0.0).accepted());  // off by default
  AssociationParams params;
  params.max_partition_m = 0.5;
  const WallAssociator guarded(params, faces);
  EXPECT_EQ(guarded.associate(behind, 0.0).outcome, AssociationOutcome::BehindOpposedFace);
  const AssociationResult near = guarded.associate(drifted, 0.0);
  ASSERT_TRUE(near.accepted()) << toString(near.outcome);
  EXPECT_EQ(*near.face_index, 0u);
  // A face farther behind than the bound is another wall, not this partition's far side.
  params.max_partition_m = 0.2;
  EXPECT_TRUE(WallAssociator(params, faces).associate(behind, 0.0).accepted());
}

TEST(WallAssociator, NearParallelTwinInteriorWallsAreAmbiguous) {
  // Two interior faces facing the same way 25 cm apart (a partition and a facing skin), both overlapping.
  const std::vector<WallFace> faces{face(0, WallClass::Interior, {0, 0}, {4, 0}, {0, 1}),
                                    face(1, WallClass::Interior, {0, 0.25}, {4, 0.25}, {0.02, 1})};
  const WallAssociator a(AssociationParams{}, faces);
  const AssociationResult r = a.associate(wall({1, 0.12}, {3, 0.12}, {0, 1}), 0.0);
  EXPECT_FALSE(r.accepted());
  EXPECT_TRUE(r.outcome == AssociationOutcome::SameClassCompetitor || r.outcome == AssociationOutcome::RunnerUpTooClose);
  // Clearly nearer one of them: accepted, to that one.
  const AssociationResult near0 = a.associate(wall({1, 0.01}, {3, 0.01}, {0, 1}), 0.0);
  ASSERT_TRUE(near0.accepted()) << toString(near0.outcome);
  EXPECT_EQ(*near0.face_index, 0u);
}

TEST(WallAssociator, CompetitorCheckRejectsWhatTheMarginAlone_accepts) {
  // The twin sits at a comparable distance but overlaps less, so its score clears the 1.6x margin; the
  // same-class competitor test still rejects.
  const std::vector<WallFace> faces{face(0, WallClass::Interior, {0, 0}, {4, 0}, {0, 1}),
                                    face(1, WallClass::Interior, {2.6, 0.2}, {6, 0.2}, {0, 1})};
  const WallAssociator a(AssociationParams{}, faces);
  const AssociationResult r = a.associate(wall({1, 0.05}, {3, 0.05}, {0, 1}), 0.0);
  ASSERT_GE(r.candidates.size(), 2u);
  EXPECT_GE(r.candidates[1].score, 1.6 * r.candidates[0].score);
  EXPECT_EQ(r.outcome, AssociationOutcome::SameClassCompetitor);
}

TEST(WallAssociator, AFaceHiddenBehindTheBestOneIsNoRival) {
  // floor_4's core: the shaft wall's face (x = 0) and a lining 0.4 m behind it facing the same way; the
  // wall fitted 0.12 m behind the shaft wall's line has the lining at 0.28 m, within 2 x 0.12 + 0.1 m.
  // While the shaft wall stands no camera on its side sees the lining.
  const std::vector<WallFace> faces{face(0, WallClass::Interior, {0, 4.5}, {0, 0}, {1, 0}),
                                    face(1, WallClass::Interior, {-0.4, 4.1}, {-0.4, 2.1}, {1, 0})};
  const DetectedWall w = wall({-0.12, 0.2}, {-0.12, 4.3}, {1, 0});
  const AssociationResult r = WallAssociator(AssociationParams{}, faces).associate(w, 0.0);
  ASSERT_TRUE(r.accepted()) << toString(r.outcome);
  EXPECT_EQ(*r.face_index, 0u);
  EXPECT_EQ(r.candidates.size(), 1u);  // the hidden face is not listed
  AssociationParams competing;
  competing.hidden_faces_compete = true;
  EXPECT_EQ(WallAssociator(competing, faces).associate(w, 0.0).outcome, AssociationOutcome::SameClassCompetitor);
  // A face behind that reaches past the best one's end is seen there: it still competes.
  const std::vector<WallFace> longer{faces[0], face(1, WallClass::Interior, {-0.4, 6.0}, {-0.4, 2.1}, {1, 0})};
  EXPECT_EQ(WallAssociator(AssociationParams{}, longer).associate(w, 0.0).outcome, AssociationOutcome::SameClassCompetitor);
  // A lining 0.1 m behind, within the hidden-face depth, is told from its wall by nothing as-built
  // offsets and fit noise do not blur: it stays a rival.
  const std::vector<WallFace> lining{faces[0], face(1, WallClass::Interior, {-0.1, 4.1}, {-0.1, 2.1}, {1, 0})};
  EXPECT_EQ(WallAssociator(AssociationParams{}, lining).associate(wall({-0.03, 0.2}, {-0.03, 4.3}, {1, 0}), 0.0).outcome,
            AssociationOutcome::SameClassCompetitor);
  // The face in front of the best one is never hidden by it: a wall on the lining's extent nearer the
  // lining (the shaft wall perhaps not built) is refused.
  const DetectedWall behind = wall({-0.28, 2.2}, {-0.28, 4.0}, {1, 0});
  EXPECT_FALSE(WallAssociator(AssociationParams{}, faces).associate(behind, 0.0).accepted());
}

TEST(WallAssociator, WallBeyondTheGateHasNoCandidateUntilDriftOpensIt) {
  const WallAssociator a(AssociationParams{}, {face(0, WallClass::Interior, {0, 0}, {4, 0}, {0, 1})});
  const DetectedWall w = wall({1, 1.6}, {3, 1.6}, {0, 1});  // 1.6 m off: beyond d0 = 1 m
  EXPECT_EQ(a.associate(w, 0.0).outcome, AssociationOutcome::NoCandidate);
  // After 10 m without a correction the gate is 2 m; at 40 m the distance is saturated too.
  const AssociationResult grown = a.associate(w, 10.0);
  ASSERT_FALSE(grown.candidates.empty());
  EXPECT_NEAR(grown.gate_m, 2.0, 1e-12);
  const AssociationResult saturated = a.associate(w, 40.0);
  ASSERT_TRUE(saturated.accepted()) << toString(saturated.outcome);
  EXPECT_NEAR(saturated.candidates[0].delta_d_effective, 1.0, 1e-12);
  // Interior gates stop at 2.5 m however long the drift.
  EXPECT_EQ(a.associate(wall({1, 2.6}, {3, 2.6}, {0, 1}), 1000.0).outcome, AssociationOutcome::NoCandidate);
}

TEST(WallAssociator, ScoreAboveTheClassCeilingIsRejected) {
  const WallAssociator a(AssociationParams{}, {face(0, WallClass::Interior, {0, 0}, {4, 0}, {0, 1})});
  // 15 degrees off (6 * 0.26 = 1.57 > 1.2).
  const double t = 15.0 * M_PI / 180.0;
  EXPECT_EQ(a.associate(wall({1, 0.1}, {3, 0.1}, {std::sin(t), std::cos(t)}), 0.0).outcome,
            AssociationOutcome::AboveCeiling);
}

TEST(WallAssociator, CollinearPieceBeyondADoorDoesNotCompete) {
  const std::vector<WallFace> faces{face(0, WallClass::Interior, {0, 0}, {4, 0}, {0, 1}),
                                    face(1, WallClass::Interior, {5, 0}, {9, 0}, {0, 1})};
  const WallAssociator a(AssociationParams{}, faces);
  const AssociationResult r = a.associate(wall({1, 0.05}, {3.5, 0.05}, {0, 1}), 0.0);
  ASSERT_TRUE(r.accepted()) << toString(r.outcome);
  EXPECT_EQ(*r.face_index, 0u);
}

}  // namespace
}  // namespace mvp
