#include "core/io/asl_dataset.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <string_view>

#include "core/error.hpp"

namespace fs = std::filesystem;

namespace mvp {
namespace {

constexpr std::size_t kImuFieldCount = 7;  // timestamp, w_x, w_y, w_z, a_x, a_y, a_z

std::string_view trim(std::string_view text) {
  const std::size_t begin = text.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

std::vector<std::string_view> splitCsvFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    fields.push_back(trim(line.substr(begin, comma == std::string_view::npos ? comma : comma - begin)));
    if (comma == std::string_view::npos) return fields;
    begin = comma + 1;
  }
}

bool parseInteger(std::string_view text, std::int64_t* value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return ec == std::errc() && end == text.data() + text.size();
}

bool parseFiniteDouble(std::string_view text, double* value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return ec == std::errc() && end == text.data() + text.size() && std::isfinite(*value);
}


// Calls `on_row(fields, line_number)` for every line that is neither blank nor a '#' comment.
template <typename OnRow>
void forEachCsvRow(const std::string& csv_path, OnRow on_row) {
  std::ifstream in(csv_path);
  if (!in) throw Error(csv_path, "", "cannot open file");
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    on_row(splitCsvFields(content), line_number);
  }
  if (in.bad()) throw Error(csv_path, "", "read error");
}

std::int64_t parseTimestamp(std::string_view field, const std::optional<std::int64_t>& previous,
                            const std::string& csv_path, std::size_t line_number) {
  std::int64_t t_ns = 0;
  if (!parseInteger(field, &t_ns)) {
    throw Error(csv_path, lineLocation(line_number),
                "timestamp '" + std::string(field) + "' is not an integer number of nanoseconds");
  }
  if (previous && t_ns <= *previous) {
    throw Error(csv_path, lineLocation(line_number),
                "timestamp " + std::to_string(t_ns) + " is not after the previous row's " + std::to_string(*previous));
  }
  return t_ns;
}

std::vector<ImageRecord> readImageList(const fs::path& camera_dir) {
  const std::string csv_path = (camera_dir / "data.csv").string();
  std::vector<ImageRecord> records;
  std::optional<std::int64_t> previous_ns;
  forEachCsvRow(csv_path, [&](const std::vector<std::string_view>& fields, std::size_t line_number) {
    if (fields.size() != 2 || fields[1].empty()) {
      throw Error(csv_path, lineLocation(line_number), "expected 'timestamp [ns],filename'");
    }
    previous_ns = parseTimestamp(fields[0], previous_ns, csv_path, line_number);
    const fs::path image_path = camera_dir / "data" / fs::path(fields[1]);
    std::error_code ec;
    if (!fs::is_regular_file(image_path, ec)) {
      throw Error(csv_path, lineLocation(line_number), "image file " + image_path.string() + " does not exist");
    }
    records.push_back({*previous_ns, image_path.string()});
  });
  return records;
}

std::vector<ImuSample> readImuCsv(const std::string& csv_path) {
  std::vector<ImuSample> samples;
  std::optional<std::int64_t> previous_ns;
  forEachCsvRow(csv_path, [&](const std::vector<std::string_view>& fields, std::size_t line_number) {
    if (fields.size() != kImuFieldCount) {
      throw Error(csv_path, lineLocation(line_number),
                  "expected 7 fields (timestamp [ns], w_x, w_y, w_z, a_x, a_y, a_z), found " +
                      std::to_string(fields.size()));
    }
    previous_ns = parseTimestamp(fields[0], previous_ns, csv_path, line_number);
    double values[kImuFieldCount - 1];
    for (std::size_t i = 1; i < kImuFieldCount; ++i) {
      if (!parseFiniteDouble(fields[i], &values[i - 1])) {
        throw Error(csv_path, lineLocation(line_number),
                    "field " + std::to_string(i + 1) + " '" + std::string(fields[i]) + "' is not a finite number");
      }
    }
    ImuSample sample;
    sample.t = nanosecondsToSeconds(*previous_ns);
    sample.gyro = Eigen::Vector3d(values[0], values[1], values[2]);
    sample.accel = Eigen::Vector3d(values[3], values[4], values[5]);
    samples.push_back(sample);
  });
  return samples;
}

std::string cameraFolderName(std::size_t index) { return "cam" + std::to_string(index); }

std::string existingPath(const fs::path& path) {
  std::error_code ec;
  return fs::exists(path, ec) ? path.string() : std::string();
}

}  // namespace

double nanosecondsToSeconds(std::int64_t t_ns) {
  return static_cast<double>(t_ns / 1'000'000'000) + static_cast<double>(t_ns % 1'000'000'000) * 1e-9;
}

AslDataset AslDataset::open(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir, "", "dataset folder does not exist");
  AslDataset dataset;
  dataset.outer_dir_ = dir;
  const bool euroc_layout = !fs::exists(fs::path(dir) / "cam0", ec) && fs::is_directory(fs::path(dir) / "mav0", ec);
  dataset.root_ = euroc_layout ? (fs::path(dir) / "mav0").string() : dir;
  const fs::path root(dataset.root_);
  // cam0 is required (its missing data.csv is the error); further cameras are the consecutive folders.
  dataset.images_.push_back(readImageList(root / cameraFolderName(0)));
  for (std::size_t i = 1; fs::is_directory(root / cameraFolderName(i), ec); ++i) {
    dataset.images_.push_back(readImageList(root / cameraFolderName(i)));
  }
  dataset.imu_ = readImuCsv((root / "imu0" / "data.csv").string());
  return dataset;
}

const std::vector<ImageRecord>& AslDataset::images(std::size_t cam) const {
  if (cam >= images_.size()) {
    throw Error(root_, "", "camera " + std::to_string(cam) + " requested, the dataset has " +
                               std::to_string(images_.size()));
  }
  return images_[cam];
}

cv::Mat AslDataset::loadImage(std::size_t cam, std::size_t index) const {
  const std::vector<ImageRecord>& records = images(cam);
  if (index >= records.size()) {
    throw Error(root_, "", cameraFolderName(cam) + " image " + std::to_string(index) + " requested, it has " +
                               std::to_string(records.size()));
  }
  cv::Mat image = cv::imread(records[index].path, cv::IMREAD_GRAYSCALE);
  if (image.empty()) throw Error(records[index].path, "", "cannot decode image");
  return image;
}

std::string AslDataset::calibDir() const {
  const std::string calib = path("calib");
  std::error_code ec;
  return fs::is_directory(calib, ec) ? calib : std::string();
}

std::string AslDataset::path(const std::string& relative) const {
  std::string found = existingPath(fs::path(root_) / relative);
  if (found.empty() && outer_dir_ != root_) found = existingPath(fs::path(outer_dir_) / relative);
  return found;
}

}  // namespace mvp
