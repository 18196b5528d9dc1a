#pragma once
// A dataset with a small generated floor plan (a 10 m x 8 m room around the synthetic motion, origin moved
// by floorplan.yaml) and a run with a drifting trajectory and walls of every status, for the plot tests.
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "tests/eval/wall_test_support.hpp"
#include "tests/support/synthetic_dataset.hpp"

namespace mvp::eval::test {

struct PlotFolders {
  std::string dataset;
  std::string run;
};

inline PlotFolders writePlotScene(const std::string& root, bool with_walls_gt = true) {
  PlotFolders folders{root + "/dataset", root + "/run"};
  mvp::test::SyntheticDatasetOptions options;
  options.duration_s = 20.0;
  options.imu_rate_hz = 100.0;  // the plot reads no IMU: keep the dataset small
  const std::vector<StampedPose> ground_truth = mvp::test::writeSyntheticDataset(folders.dataset, options);

  // Plan: x in [-5, 5], y in [-4, 4] at 0.01 m/px; outer walls 15 cm, one interior wall with a door.
  cv::Mat plan(800, 1000, CV_8UC1, cv::Scalar(255));
  cv::rectangle(plan, {0, 0}, {999, 799}, cv::Scalar(0), 15);
  cv::rectangle(plan, {600, 0}, {612, 450}, cv::Scalar(0), cv::FILLED);  // x = 1.0 .. 1.12 m, y = -0.5 .. 4 m
  cv::rectangle(plan, {300, 700}, {340, 740}, cv::Scalar(0), cv::FILLED);  // a column
  cv::imwrite(folders.dataset + "/floorplan.png", plan);
  std::ofstream(folders.dataset + "/floorplan.yaml") << "resolution: 0.01\norigin: [-5.0, -4.0]\nlayers: {}\n";

  std::filesystem::create_directories(folders.run);
  std::vector<StampedPose> estimate = ground_truth;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const double s = static_cast<double>(i) / estimate.size();
    estimate[i].pose.translation() += Eigen::Vector3d(0.4 * s, -0.3 * s * s, 0.05 * s);  // growing drift
  }
  writeTum(folders.run + "/trajectory.tum", estimate);

  const WallFace north = face({-4.85, 3.85}, {4.85, 3.85}, {0, -1}, "exterior");
  const WallFace south = face({-4.85, -3.85}, {4.85, -3.85}, {0, 1}, "exterior");
  const WallFace west = face({-4.85, -3.85}, {-4.85, 3.85}, {1, 0}, "exterior");
  const WallFace east = face({4.85, -3.85}, {4.85, 3.85}, {-1, 0}, "exterior");
  const WallFace inner = face({0.99, -0.5}, {0.99, 3.85}, {-1, 0});
  if (with_walls_gt) {
    writeWalls(folders.dataset + "/walls_gt.json",
               {groundTruthWall(north), groundTruthWall(south), groundTruthWall(west), groundTruthWall(east),
                groundTruthWall(inner)},
               true);
  }
  writeWalls(folders.run + "/walls.json",
             {detectedWall(face({-4.0, 3.8}, {3.0, 3.83}, {0, -1}), north),           // correct match
              detectedWall(face({-4.8, -3.0}, {-4.75, 3.0}, {1, 0}), east),           // wrong match
              detectedWall(face({1.05, 0.0}, {1.0, 3.0}, {-1, 0}), std::nullopt),      // not matched
              detectedWall(face({-2.0, 1.0}, {-1.0, 2.0}, {0.7071, -0.7071}), north),  // nothing there
              detectedWall(face({4.8, -2.0}, {4.8, 2.0}, {-1, 0}), std::nullopt, "tentative")},
             false);
  return folders;
}

}  // namespace mvp::eval::test
