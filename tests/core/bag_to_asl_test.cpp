#include "core/io/ros2/bag_to_asl.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/io/asl_dataset.hpp"
#include "core/io/ros2/ros2_bag.hpp"
#include "core/io/ros2/sensor_messages.hpp"
#include "core/io/tum.hpp"
#include "tests/support/hilti_bag.hpp"
#include "tests/support/shared_data.hpp"

namespace fs = std::filesystem;

namespace mvp {
namespace {

std::vector<std::uint8_t> slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(BagToAsl, ConvertsLosslesslyToADatasetTheReaderLoads) {
  const std::string dir = test::scratchDir();
  const std::string bag = test::writeHiltiBag(dir, "floor_1_2025-05-05_run_1");
  BagConversionOptions options;
  options.bag = bag;
  options.output = dir + "/dataset";
  const BagConversionSummary summary = convertBagToAsl(options);
  EXPECT_EQ(summary.images_written, (std::vector<std::size_t>{10, 10}));
  EXPECT_EQ(summary.imu_written, 330u);
  EXPECT_FALSE(fs::exists(dir + "/dataset/calib"));

  const AslDataset dataset = AslDataset::open(dir + "/dataset");
  ASSERT_EQ(dataset.cameraCount(), 2u);
  ASSERT_EQ(dataset.imu().size(), 330u);
  // IMU values survive the text round trip exactly; the IMU before the first image is kept.
  EXPECT_EQ(dataset.imu()[17].gyro.x(), test::testImuValue(17, 0));
  EXPECT_EQ(dataset.imu()[329].accel.z(), test::testImuValue(329, 5));
  EXPECT_LT(dataset.imu().front().t, dataset.images(0).front().t_ns * 1e-9);
  // Header stamps with the +10000 s shift, in ns.
  EXPECT_EQ(dataset.images(0).front().t_ns, 10000LL * 1000000000LL);
  // The image file holds the bag's payload byte for byte.
  Ros2BagReader reader(bag);
  reader.selectTopics({"/cam1/image_raw/compressed"});
  BagMessage message;
  ASSERT_TRUE(reader.next(&message));
  const CompressedImageMessage first = decodeCompressedImage(message.data, message.context);
  EXPECT_EQ(slurp(dataset.images(1).front().path), first.data);
  const cv::Mat gray = dataset.loadImage(1, 0);
  EXPECT_EQ(gray.type(), CV_8UC1);
  EXPECT_EQ(gray.cols, 64);
}

TEST(BagToAsl, CorruptJpegIsSkippedAndCounted) {
  const std::string dir = test::scratchDir();
  BagConversionOptions options;
  options.bag = test::writeHiltiBag(dir, "bag", {.corrupt_frame = 3});
  options.output = dir + "/dataset";
  const BagConversionSummary summary = convertBagToAsl(options);
  EXPECT_EQ(summary.images_skipped, 1u);
  EXPECT_EQ(summary.images_written, (std::vector<std::size_t>{9, 10}));
  EXPECT_EQ(AslDataset::open(dir + "/dataset").images(0).size(), 9u);
}

TEST(BagToAsl, CopiesCalibrationAndWritesTheInitialPoseAndPlan) {
  MVP_SHARED_DATA_OR_SKIP(calib, "hilti2026/calibration/kalibr_imucam_chain.yaml");
  MVP_SHARED_DATA_OR_SKIP(init, "hilti2026/groundtruth/init_gt_poses.csv");
  MVP_SHARED_DATA_OR_SKIP(plans, "hilti2026/floorplans/masks_with_windows");
  const std::string dir = test::scratchDir();
  BagConversionOptions options;
  options.bag = test::writeHiltiBag(dir, "floor_1_2025-05-05_run_1");
  options.output = dir + "/dataset";
  options.calibration = calib;
  options.init_poses_csv = init;
  options.floorplans_dir = plans;
  convertBagToAsl(options);
  for (const char* file : {"calib/kalibr_imucam_chain.yaml", "calib/kalibr_imu_chain.yaml", "calib/mask_cam0.png",
                           "calib/mask_cam1.png", "floorplan.png", "init_pose.tum"}) {
    EXPECT_TRUE(fs::exists(dir + "/dataset/" + file)) << file;
  }
  const StampedPose pose = readTum(dir + "/dataset/init_pose.tum").front();
  EXPECT_NEAR(pose.t, 10005.005009, 1e-6);
  EXPECT_NEAR(pose.pose.translation().x(), 36.952608753435065, 1e-9);
}

TEST(BagToAsl, WrongTypeOnATopicIsAnError) {
  const std::string dir = test::scratchDir();
  {
    Ros2BagWriter bag(dir + "/bag");
    bag.addTopic("/cam0/image_raw/compressed", "sensor_msgs/msg/Image");
    bag.addTopic("/cam1/image_raw/compressed", kCompressedImageType);
    bag.addTopic("/imu/data_raw", kImuType);
  }
  BagConversionOptions options;
  options.bag = dir + "/bag";
  options.output = dir + "/dataset";
  try {
    convertBagToAsl(options);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("carries sensor_msgs/msg/Image, expected sensor_msgs/msg/CompressedImage"),
              std::string::npos)
        << e.what();
  }
}

TEST(BagToAsl, UnknownSequenceForTheInitialPoseIsAnError) {
  const std::string dir = test::scratchDir();
  std::ofstream(dir + "/init.csv") << "#Sequence Name,Floor Plan,timestamp,tx,ty,tz,qx,qy,qz,qw\n"
                                      "floor_9_2025-01-01_run_1,floor_9.png,10005.0,1,2,3,0,0,0,1\n";
  BagConversionOptions options;
  options.bag = test::writeHiltiBag(dir, "floor_1_2025-05-05_run_1");
  options.output = dir + "/dataset";
  options.init_poses_csv = dir + "/init.csv";
  try {
    convertBagToAsl(options);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no initial pose for sequence 'floor_1_2025-05-05_run_1'"), std::string::npos);
  }
}

}  // namespace
}  // namespace mvp
