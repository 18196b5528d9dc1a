#include "core/io/hilti_submission.hpp"

#include <gtest/gtest.h>
#include <zip.h>

#include <filesystem>

#include "core/error.hpp"
#include "core/io/json_file.hpp"
#include "core/io/tum.hpp"
#include "tests/support/shared_data.hpp"

namespace fs = std::filesystem;

namespace mvp {
namespace {

std::string makeRun(const std::string& dir, const std::string& dataset_name, std::size_t poses, std::size_t frames) {
  const std::string run = dir + "/run_" + dataset_name;
  fs::create_directories(run);
  std::vector<StampedPose> trajectory;
  for (std::size_t i = 0; i < poses; ++i) trajectory.push_back({10000.0 + 0.0334 * i, SE3()});
  writeTum(run + "/trajectory.tum", trajectory);
  writeJsonFile(run + "/run.json", {{"frames", frames}, {"dataset", "/data/" + dataset_name + "/"}});
  return run;
}

TEST(HiltiSubmission, ZipsOneFilePerRunNamedBySequence) {
  const std::string dir = test::scratchDir();
  const std::vector<std::string> runs = {makeRun(dir, "floor_1_2025-05-05_run_1", 100, 100),
                                         makeRun(dir, "floor_UG1_2025-12-02_run_2", 50, 100)};
  const auto entries = collectSubmission(runs, {});
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].sequence, "floor_1_2025-05-05_run_1");
  EXPECT_DOUBLE_EQ(entries[1].coverage(), 0.5);
  writeSubmission(entries, dir + "/submission.zip");

  int error = 0;
  zip_t* archive = zip_open((dir + "/submission.zip").c_str(), ZIP_RDONLY, &error);
  ASSERT_NE(archive, nullptr);
  ASSERT_EQ(zip_get_num_entries(archive, 0), 2);
  EXPECT_STREQ(zip_get_name(archive, 0, 0), "floor_1_2025-05-05_run_1.txt");
  EXPECT_STREQ(zip_get_name(archive, 1, 0), "floor_UG1_2025-12-02_run_2.txt");
  zip_stat_t stat;
  zip_stat_index(archive, 0, 0, &stat);
  EXPECT_EQ(stat.size, fs::file_size(runs[0] + "/trajectory.tum"));
  zip_close(archive);
}

TEST(HiltiSubmission, NamesCanBeGivenAndMustBeUnique) {
  const std::string dir = test::scratchDir();
  const std::string a = makeRun(dir, "a", 3, 3);
  const std::string b = makeRun(dir, "b", 3, 3);
  EXPECT_EQ(collectSubmission({a}, {"floor_2_2025-10-28_run_1"})[0].sequence, "floor_2_2025-10-28_run_1");
  EXPECT_THROW(collectSubmission({a, b}, {"x"}), Error);
  EXPECT_THROW(collectSubmission({a, b}, {"same", "same"}), Error);
  EXPECT_THROW(collectSubmission({dir + "/missing"}, {}), Error);
}

}  // namespace
}  // namespace mvp
