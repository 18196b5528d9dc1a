#include "frontend/features/orb_extractor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "tests/frontend/rendered_demo.hpp"

namespace mvp {
namespace {

constexpr std::size_t kFrame = 40;  // walking, some seconds into the demo

TEST(OrbExtractor, SpendsTheBudgetOnKeypointsInsideTheMaskWithDescriptorsAndLevels) {
  const test::RenderedDemo& demo = test::renderedDemo();
  OrbExtractorParams params;
  params.features_per_camera = 600;
  const OrbExtractor extractor(params);
  for (std::size_t c = 0; c < 2; ++c) {
    const RigCamera& camera = demo.rig().camera(c);
    const CameraFeatures f = extractor.extract(demo.image(c, kFrame), camera, static_cast<int>(c));
    EXPECT_EQ(f.camera, static_cast<int>(c));
    EXPECT_LE(f.size(), 600u);
    EXPECT_GE(f.size(), 540u) << "camera " << c;
    ASSERT_EQ(f.descriptors.rows, static_cast<int>(f.size()));
    EXPECT_EQ(f.descriptors.cols, 32);
    ASSERT_EQ(f.bearings.size(), f.size());
    // Far enough inside the mask that no descriptor patch (radius 15 at its level) sees the black ring.
    cv::Mat inner;
    cv::erode(camera.valid_mask, inner, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(31, 31)),
              cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    std::vector<int> per_level(static_cast<std::size_t>(params.pyramid.levels), 0);
    for (const cv::KeyPoint& kp : f.keypoints) {
      EXPECT_NE(inner.at<unsigned char>(cvRound(kp.pt.y), cvRound(kp.pt.x)), 0) << kp.pt;
      ASSERT_GE(kp.octave, 0);
      ASSERT_LT(kp.octave, params.pyramid.levels);
      ++per_level[static_cast<std::size_t>(kp.octave)];
    }
    EXPECT_GT(per_level[0], per_level[3]);  // the geometric share of the budget
    EXPECT_GT(per_level[3], 0);
  }
}

TEST(OrbExtractor, CoversEveryPartOfTheValidImage) {
  const test::RenderedDemo& demo = test::renderedDemo();
  const RigCamera& camera = demo.rig().camera(0);
  const CameraFeatures f = OrbExtractor().extract(demo.image(0, kFrame), camera, 0);
  // Coarse cells of 48 px that lie wholly inside the mask: almost all of them hold a keypoint.
  constexpr int kCell = 48;
  int full_cells = 0, covered = 0;
  for (int y = 0; y + kCell <= camera.valid_mask.rows; y += kCell) {
    for (int x = 0; x + kCell <= camera.valid_mask.cols; x += kCell) {
      const cv::Rect cell(x, y, kCell, kCell);
      if (cv::countNonZero(camera.valid_mask(cell)) < kCell * kCell) continue;
      ++full_cells;
      for (const cv::KeyPoint& kp : f.keypoints) {
        if (cell.contains(cv::Point(static_cast<int>(kp.pt.x), static_cast<int>(kp.pt.y)))) {
          ++covered;
          break;
        }
      }
    }
  }
  ASSERT_GT(full_cells, 30);
  EXPECT_GE(covered, full_cells * 95 / 100) << covered << " of " << full_cells;
}

TEST(OrbExtractor, BearingsRoundTripThroughTheModelOutToTheLensEdge) {
  const test::RenderedDemo& demo = test::renderedDemo();
  const RigCamera& camera = demo.rig().camera(1);
  const CameraFeatures f = OrbExtractor().extract(demo.image(1, kFrame), camera, 1);
  double widest_deg = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_NEAR(f.bearings[i].norm(), 1.0, 1e-12);
    Eigen::Vector2d uv;
    ASSERT_TRUE(camera.model->project(f.bearings[i], &uv));
    EXPECT_NEAR(uv.x(), f.keypoints[i].pt.x, 1e-3);
    EXPECT_NEAR(uv.y(), f.keypoints[i].pt.y, 1e-3);
    widest_deg = std::max(widest_deg, std::acos(f.bearings[i].z()) * 180.0 / std::numbers::pi);
  }
  // The outer ring is used. (The demo lens's valid ring beyond 90 degrees lies in the image corners and
  // is about as narrow as the descriptor margin, so few keypoints reach past 90 here.)
  EXPECT_GT(widest_deg, 85.0);
}

TEST(OrbExtractor, RedetectsTheSameCornersUnderNewSensorNoise) {
  const test::RenderedDemo& demo = test::renderedDemo();
  const RigCamera& camera = demo.rig().camera(0);
  const OrbExtractor extractor;
  const CameraFeatures a = extractor.extract(demo.image(0, kFrame, 1), camera, 0);
  const CameraFeatures b = extractor.extract(demo.image(0, kFrame, 2), camera, 0);
  int repeated = 0;
  for (const cv::KeyPoint& kp : a.keypoints) {
    repeated += !b.grid.query(Eigen::Vector2d(kp.pt.x, kp.pt.y), 2.0, kp.octave, kp.octave).empty();
  }
  EXPECT_GT(repeated, static_cast<int>(a.size()) / 2) << repeated << " of " << a.size();
}

TEST(OrbExtractor, RejectsImagesOfTheWrongSizeOrType) {
  const test::RenderedDemo& demo = test::renderedDemo();
  const RigCamera& camera = demo.rig().camera(0);
  const OrbExtractor extractor;
  EXPECT_THROW(extractor.extract(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), camera, 0), Error);
  EXPECT_THROW(extractor.extract(cv::Mat(camera.model->height(), camera.model->width(), CV_8UC3), camera, 0), Error);
}

TEST(OrbExtractorParams, ReadsYamlAndRejectsInconsistentThresholds) {
  const Config ok = Config::fromString("{features_per_camera: 1500, levels: 6, min_fast_threshold: 5}", "test");
  const OrbExtractorParams p = OrbExtractorParams::fromConfig(ok.root());
  EXPECT_EQ(p.features_per_camera, 1500);
  EXPECT_EQ(p.pyramid.levels, 6);
  EXPECT_EQ(p.min_fast_threshold, 5);
  EXPECT_DOUBLE_EQ(p.pyramid.scale_factor, 1.2);
  const Config bad = Config::fromString("{fast_threshold: 10, min_fast_threshold: 12}", "test");
  EXPECT_THROW(OrbExtractorParams::fromConfig(bad.root()), Error);
  const Config out_of_range = Config::fromString("{levels: 0}", "test");
  EXPECT_THROW(OrbExtractorParams::fromConfig(out_of_range.root()), Error);
}

}  // namespace
}  // namespace mvp
