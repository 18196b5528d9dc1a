#include "core/io/ros2/ros2_bag.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/io/ros2/sensor_messages.hpp"
#include "tests/support/hilti_bag.hpp"
#include "tests/support/shared_data.hpp"

namespace fs = std::filesystem;

namespace mvp {
namespace {

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Ros2Bag, ReadsBackWhatWasWrittenBitExact) {
  const std::string bag_dir = test::writeHiltiBag(test::scratchDir(), "floor_1_2025-05-05_run_1");
  Ros2BagReader bag(bag_dir);
  ASSERT_EQ(bag.topics().size(), 3u);
  EXPECT_EQ(bag.topic("/imu/data_raw")->type, kImuType);
  EXPECT_EQ(bag.topic("/imu/data_raw")->message_count, 330u);
  EXPECT_EQ(bag.topic("/cam1/image_raw/compressed")->message_count, 10u);
  BagMessage message;
  int imu = 0;
  int images = 0;
  std::int64_t last = INT64_MIN;
  while (bag.next(&message)) {
    EXPECT_GE(message.receive_time_ns, last);
    last = message.receive_time_ns;
    if (message.topic == "/imu/data_raw") {
      const ImuMessageRos decoded = decodeImu(message.data, message.context);
      EXPECT_EQ(decoded.angular_velocity.y(), test::testImuValue(imu, 1));
      EXPECT_EQ(decoded.linear_acceleration.z(), test::testImuValue(imu, 5));
      ++imu;
    } else {
      const CompressedImageMessage decoded = decodeCompressedImage(message.data, message.context);
      EXPECT_EQ(decoded.format, "rgb8; jpeg compressed bgr8");
      ++images;
    }
  }
  EXPECT_EQ(imu, 330);
  EXPECT_EQ(images, 20);
}

TEST(Ros2Bag, SelectsTopicsAndRejectsUnknownOnes) {
  const std::string bag_dir = test::writeHiltiBag(test::scratchDir(), "bag");
  Ros2BagReader bag(bag_dir);
  bag.selectTopics({"/cam1/image_raw/compressed"});
  BagMessage message;
  int count = 0;
  while (bag.next(&message)) {
    EXPECT_EQ(message.topic, "/cam1/image_raw/compressed");
    ++count;
  }
  EXPECT_EQ(count, 10);
  EXPECT_NE(errorOf([&] { bag.selectTopics({"/cam2"}); }).find("topic '/cam2' is not in the bag; it has:"),
            std::string::npos);
}

TEST(Ros2Bag, WithoutMetadataTheDb3FilesAreRead) {
  const std::string bag_dir = test::writeHiltiBag(test::scratchDir(), "bag");
  fs::remove(bag_dir + "/metadata.yaml");
  Ros2BagReader bag(bag_dir);
  EXPECT_EQ(bag.topics().size(), 3u);
  BagMessage message;
  EXPECT_TRUE(bag.next(&message));
}

TEST(Ros2Bag, BadBagsAreClearErrors) {
  const std::string dir = test::scratchDir();
  EXPECT_NE(errorOf([&] { Ros2BagReader bag(dir + "/absent"); }).find("bag not found"), std::string::npos);
  fs::create_directories(dir + "/empty");
  EXPECT_NE(errorOf([&] { Ros2BagReader bag(dir + "/empty"); }).find("no metadata.yaml and no .db3"), std::string::npos);
  // MCAP storage.
  const std::string mcap = test::writeHiltiBag(dir, "mcap");
  {
    std::ofstream meta(mcap + "/metadata.yaml");
    meta << "rosbag2_bagfile_information:\n  storage_identifier: mcap\n  relative_file_paths: [x.mcap]\n";
  }
  EXPECT_NE(errorOf([&] { Ros2BagReader bag(mcap); }).find("storage 'mcap' is not supported"), std::string::npos);
  // Malformed metadata.
  {
    std::ofstream meta(mcap + "/metadata.yaml");
    meta << "rosbag2_bagfile_information: [1, 2\n";
  }
  EXPECT_NE(errorOf([&] { Ros2BagReader bag(mcap); }).find("metadata.yaml"), std::string::npos);
  // A file that is not sqlite.
  const std::string junk = dir + "/junk";
  fs::create_directories(junk);
  std::ofstream(junk + "/junk_0.db3") << "this is not a database";
  EXPECT_NE(errorOf([&] { Ros2BagReader bag(junk); }).find("junk_0.db3"), std::string::npos);
}

TEST(Ros2Bag, TruncatedBagFailsWithAnErrorNotACrash) {
  const std::string bag_dir = test::writeHiltiBag(test::scratchDir(), "bag", {.frames = 60});
  const std::string db = bag_dir + "/bag_0.db3";
  fs::resize_file(db, fs::file_size(db) / 2);
  const std::string message = errorOf([&] {
    Ros2BagReader bag(bag_dir);
    BagMessage m;
    while (bag.next(&m)) {
    }
  });
  EXPECT_NE(message.find("bag_0.db3"), std::string::npos) << message;
}

}  // namespace
}  // namespace mvp
