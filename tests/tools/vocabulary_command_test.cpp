// `mvp_slam vocabulary`: trains on image folders and dataset folders; bad input is a one-line error.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "frontend/place_recognition/orb_vocabulary.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/shared_data.hpp"
#include "tests/support/synthetic_dataset.hpp"

namespace mvp {
namespace {

using test::lineCount;
using test::runCli;
using Result = test::CliResult;

void expectOneLineError(const Result& result, const std::string& expected) {
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(lineCount(result.output), 1u) << result.output;
  EXPECT_NE(result.output.find(expected), std::string::npos) << result.output;
}

// Blurred noise: corners everywhere.
void writeTexturedImages(const std::string& dir, int count) {
  std::filesystem::create_directories(dir);
  cv::RNG rng(3);
  for (int i = 0; i < count; ++i) {
    cv::Mat image(240, 320, CV_8UC1);
    rng.fill(image, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(image, image, cv::Size(5, 5), 1.5);
    cv::imwrite(dir + "/" + std::to_string(i) + ".png", image);
  }
}

TEST(VocabularyCommand, TrainsOnAnImageFolder) {
  const std::string dir = test::scratchDir();
  writeTexturedImages(dir + "/images", 4);
  const Result result =
      runCli("vocabulary --images " + dir + "/images --images-every 2 --levels 2 --out " + dir + "/voc.bin");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("training on 2 images"), std::string::npos) << result.output;
  const OrbVocabulary vocabulary = OrbVocabulary::load(dir + "/voc.bin");
  EXPECT_EQ(vocabulary.levels(), 2);
  EXPECT_GT(vocabulary.wordCount(), 10u);
}

TEST(VocabularyCommand, TrainsOnARealDatasetFolder) {
  MVP_SHARED_DATA_OR_SKIP(euroc, "euroc-v101-micro");
  const std::string dir = test::scratchDir();
  const Result result = runCli("vocabulary --dataset " + euroc + " --every 10 --levels 3 --out " + dir + "/voc.bin");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  // 30 frames of two cameras, every 10th.
  EXPECT_NE(result.output.find("training on 6 images"), std::string::npos) << result.output;
  EXPECT_GT(OrbVocabulary::load(dir + "/voc.bin").wordCount(), 100u);
}

TEST(VocabularyCommand, BadInputIsAOneLineError) {
  const std::string dir = test::scratchDir();
  expectOneLineError(runCli("-q vocabulary --dataset " + dir + "/absent --out " + dir + "/voc.bin"), "dataset folder not found");
  expectOneLineError(runCli("-q vocabulary --images " + dir + "/absent --out " + dir + "/voc.bin"), "image folder not found");
  std::filesystem::create_directories(dir + "/empty");
  expectOneLineError(runCli("-q vocabulary --images " + dir + "/empty --out " + dir + "/voc.bin"), "no .png or .jpg images");
  expectOneLineError(runCli("-q vocabulary --out " + dir + "/voc.bin"), "give at least one --dataset or --images");
  // The synthetic dataset's images are tiny stand-ins, not of the calibration's size.
  test::SyntheticDatasetOptions options;
  options.duration_s = 1.0;
  test::writeSyntheticDataset(dir + "/small", options);
  expectOneLineError(runCli("-q vocabulary --dataset " + dir + "/small --out " + dir + "/voc.bin"), "cam0/data/");
  // Flat images: no corners, nothing to train on.
  std::filesystem::create_directories(dir + "/flat");
  cv::imwrite(dir + "/flat/0.png", cv::Mat(240, 320, CV_8UC1, cv::Scalar(128)));
  expectOneLineError(runCli("-q vocabulary --images " + dir + "/flat --out " + dir + "/voc.bin"), "no descriptors");
  EXPECT_FALSE(std::filesystem::exists(dir + "/voc.bin"));
}

}  // namespace
}  // namespace mvp
