#include "core/io/asl_dataset.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "tests/support/shared_data.hpp"

namespace fs = std::filesystem;

namespace mvp {
namespace {

constexpr std::int64_t kFirstEurocStampNs = 1403715273262142976;

std::vector<std::string> readLines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void writeLines(const fs::path& path, const std::vector<std::string>& lines) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path);
  for (const std::string& line : lines) out << line << '\n';
}

// A small flat-layout dataset in the scratch folder: the header and first rows of the EuRoC snippet's
// cam0 and imu0 CSVs, with their images.
class SmallDataset : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string euroc = test::sharedDataPath("euroc-v101-micro/mav0");
    if (euroc.empty()) GTEST_SKIP() << "shared data not found: euroc-v101-micro";
    dir_ = test::scratchDir();
    cam_rows_ = readLines(fs::path(euroc) / "cam0" / "data.csv");
    cam_rows_.resize(4);  // header + 3 images
    imu_rows_ = readLines(fs::path(euroc) / "imu0" / "data.csv");
    imu_rows_.resize(11);  // header + 10 samples
    fs::create_directories(fs::path(dir_) / "cam0" / "data");
    for (std::size_t i = 1; i < cam_rows_.size(); ++i) {
      const std::string name = cam_rows_[i].substr(cam_rows_[i].find(',') + 1);
      fs::copy_file(fs::path(euroc) / "cam0" / "data" / name, fs::path(dir_) / "cam0" / "data" / name);
    }
    writeFiles();
  }

  void writeFiles() const {
    writeLines(fs::path(dir_) / "cam0" / "data.csv", cam_rows_);
    writeLines(fs::path(dir_) / "imu0" / "data.csv", imu_rows_);
  }

  // Writes the (corrupted) rows, opens the dataset and returns the error, failing when none is thrown.
  Error openError() const {
    writeFiles();
    try {
      AslDataset::open(dir_);
    } catch (const Error& e) {
      return e;
    }
    ADD_FAILURE() << "AslDataset::open did not throw";
    return Error("", "", "");
  }

  std::string camCsv() const { return (fs::path(dir_) / "cam0" / "data.csv").string(); }
  std::string imuCsv() const { return (fs::path(dir_) / "imu0" / "data.csv").string(); }

  std::string dir_;
  std::vector<std::string> cam_rows_;
  std::vector<std::string> imu_rows_;
};

TEST(AslDataset, OpensEurocMicroSnippetFromEitherFolder) {
  MVP_SHARED_DATA_OR_SKIP(dir, "euroc-v101-micro");
  for (const std::string& given : {dir, dir + "/mav0"}) {
    const AslDataset dataset = AslDataset::open(given);
    EXPECT_EQ(dataset.root(), dir + "/mav0");
    ASSERT_EQ(dataset.cameraCount(), 2u);
    ASSERT_EQ(dataset.images(0).size(), 30u);
    ASSERT_EQ(dataset.images(1).size(), 30u);
    EXPECT_EQ(dataset.images(0).front().t_ns, kFirstEurocStampNs);
    EXPECT_EQ(dataset.images(1).front().t_ns, kFirstEurocStampNs);
    EXPECT_EQ(dataset.images(0).back().t_ns, 1403715274712143104);
    EXPECT_EQ(dataset.images(0).front().path, dir + "/mav0/cam0/data/1403715273262142976.png");
    ASSERT_EQ(dataset.imu().size(), 391u);
    EXPECT_NEAR(dataset.imu().front().t, 1403715273.262142976, 1e-6);
    EXPECT_DOUBLE_EQ(dataset.imu().front().gyro.x(), -0.0020943951023931952);
    EXPECT_DOUBLE_EQ(dataset.imu().front().accel.z(), -3.6938381666666662);
    EXPECT_NEAR(dataset.imu()[1].t - dataset.imu()[0].t, 0.005, 1e-6);
    EXPECT_TRUE(dataset.calibDir().empty());
    EXPECT_TRUE(dataset.path("floorplan.png").empty());
    EXPECT_EQ(dataset.path("body.yaml"), dir + "/mav0/body.yaml");
  }
}

TEST(AslDataset, LoadsImagesAsEightBitGray) {
  MVP_SHARED_DATA_OR_SKIP(dir, "euroc-v101-micro");
  const AslDataset dataset = AslDataset::open(dir);
  const cv::Mat image = dataset.loadImage(1, 29);
  EXPECT_EQ(image.type(), CV_8UC1);
  EXPECT_EQ(image.cols, 752);
  EXPECT_EQ(image.rows, 480);
  EXPECT_THROW(dataset.loadImage(1, 30), Error);
  EXPECT_THROW(dataset.loadImage(2, 0), Error);
  EXPECT_THROW(dataset.images(2), Error);
}

TEST_F(SmallDataset, OpensAndFindsPlanFilesAndCalib) {
  const AslDataset dataset = AslDataset::open(dir_);
  EXPECT_EQ(dataset.root(), dir_);
  EXPECT_EQ(dataset.cameraCount(), 1u);
  EXPECT_EQ(dataset.images(0).size(), 3u);
  EXPECT_EQ(dataset.imu().size(), 10u);
  EXPECT_TRUE(dataset.calibDir().empty());
  fs::create_directories(fs::path(dir_) / "calib");
  std::ofstream(fs::path(dir_) / "init_pose.tum") << "10005 0 0 0 0 0 0 1\n";
  EXPECT_EQ(dataset.calibDir(), dir_ + "/calib");
  EXPECT_EQ(dataset.path("init_pose.tum"), dir_ + "/init_pose.tum");
  EXPECT_TRUE(dataset.path("groundtruth.tum").empty());
}

TEST_F(SmallDataset, PlanFilesBesideMav0AreFound) {
  const fs::path outer = fs::path(dir_) / "outer";
  fs::create_directories(outer / "mav0");
  fs::rename(fs::path(dir_) / "cam0", outer / "mav0" / "cam0");
  fs::rename(fs::path(dir_) / "imu0", outer / "mav0" / "imu0");
  std::ofstream(outer / "floorplan.png") << "not read here";
  const AslDataset dataset = AslDataset::open(outer.string());
  EXPECT_EQ(dataset.root(), (outer / "mav0").string());
  EXPECT_EQ(dataset.path("floorplan.png"), (outer / "floorplan.png").string());
}

TEST_F(SmallDataset, MissingImuCsvIsAnError) {
  fs::remove(imuCsv());
  try {
    AslDataset::open(dir_);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.source(), imuCsv());
  }
}

TEST_F(SmallDataset, MissingCam0CsvIsAnError) {
  fs::remove(camCsv());
  try {
    AslDataset::open(dir_);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.source(), camCsv());
  }
}

TEST_F(SmallDataset, MissingFolderIsAnError) {
  EXPECT_THROW(AslDataset::open(dir_ + "/absent"), Error);
}

TEST_F(SmallDataset, DuplicateImageTimestampNamesTheLine) {
  cam_rows_[3] = cam_rows_[2];
  const Error e = openError();
  EXPECT_EQ(e.source(), camCsv());
  EXPECT_EQ(e.location(), "line 4");
  EXPECT_NE(std::string(e.what()).find(camCsv() + ", line 4"), std::string::npos) << e.what();
}

TEST_F(SmallDataset, ImuTimestampGoingBackNamesTheLine) {
  std::swap(imu_rows_[5], imu_rows_[6]);
  const Error e = openError();
  EXPECT_EQ(e.source(), imuCsv());
  EXPECT_EQ(e.location(), "line 7");
}

TEST_F(SmallDataset, ShortImuRowNamesTheLine) {
  imu_rows_[8] = imu_rows_[8].substr(0, imu_rows_[8].rfind(','));
  const Error e = openError();
  EXPECT_EQ(e.source(), imuCsv());
  EXPECT_EQ(e.location(), "line 9");
}

TEST_F(SmallDataset, NonNumericImuFieldNamesTheLine) {
  imu_rows_[2].replace(imu_rows_[2].find(',') + 1, 1, "x");
  const Error e = openError();
  EXPECT_EQ(e.location(), "line 3");
}

TEST_F(SmallDataset, FractionalTimestampIsAnError) {
  imu_rows_[1].insert(imu_rows_[1].find(','), ".5");
  EXPECT_EQ(openError().location(), "line 2");
}

TEST_F(SmallDataset, ListedImageThatDoesNotExistNamesTheLine) {
  cam_rows_.push_back("1403715273412142848,1403715273412142848.png");
  const Error e = openError();
  EXPECT_EQ(e.source(), camCsv());
  EXPECT_EQ(e.location(), "line 5");
  EXPECT_NE(e.reason().find("1403715273412142848.png"), std::string::npos);
}

TEST_F(SmallDataset, CorruptImageOpensButThrowsWhenLoaded) {
  const AslDataset dataset = AslDataset::open(dir_);
  std::ofstream(dataset.images(0)[1].path, std::ios::trunc) << "\x89PNG broken";
  EXPECT_EQ(dataset.loadImage(0, 0).type(), CV_8UC1);
  try {
    dataset.loadImage(0, 1);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.source(), dataset.images(0)[1].path);
  }
  EXPECT_EQ(dataset.loadImage(0, 2).type(), CV_8UC1);
}

TEST_F(SmallDataset, SecondCameraIsReadWhenItsFolderExists) {
  fs::copy(fs::path(dir_) / "cam0", fs::path(dir_) / "cam1", fs::copy_options::recursive);
  fs::copy(fs::path(dir_) / "cam0", fs::path(dir_) / "cam3", fs::copy_options::recursive);  // not consecutive
  const AslDataset dataset = AslDataset::open(dir_);
  EXPECT_EQ(dataset.cameraCount(), 2u);
  EXPECT_EQ(dataset.images(1).size(), 3u);
}

}  // namespace
}  // namespace mvp
