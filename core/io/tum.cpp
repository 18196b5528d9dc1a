#include "core/io/tum.hpp"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "core/error.hpp"

namespace mvp {
namespace {

// Files written with 6 decimals have norms ~1e-6 off 1; a norm further off than this is not rounding.
constexpr double kQuaternionNormTolerance = 1e-3;

std::vector<std::string_view> splitOnWhitespace(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t pos = 0;
  while (pos < line.size()) {
    const std::size_t begin = line.find_first_not_of(" \t\r", pos);
    if (begin == std::string_view::npos) break;
    const std::size_t end = std::min(line.find_first_of(" \t\r", begin), line.size());
    fields.push_back(line.substr(begin, end - begin));
    pos = end;
  }
  return fields;
}

bool parseFiniteDouble(std::string_view text, double* value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return ec == std::errc() && end == text.data() + text.size() && std::isfinite(*value);
}

StampedPose parseLine(const std::vector<std::string_view>& fields, const std::string& path,
                      std::size_t line_number) {
  if (fields.size() != 8) {
    throw Error(path, lineLocation(line_number),
                "expected 8 fields (t tx ty tz qx qy qz qw), found " + std::to_string(fields.size()));
  }
  double v[8];
  for (std::size_t i = 0; i < 8; ++i) {
    if (!parseFiniteDouble(fields[i], &v[i])) {
      throw Error(path, lineLocation(line_number),
                  "field " + std::to_string(i + 1) + " '" + std::string(fields[i]) + "' is not a finite number");
    }
  }
  const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);  // Eigen takes w first
  if (std::abs(q.norm() - 1.0) > kQuaternionNormTolerance) {
    throw Error(path, lineLocation(line_number),
                "quaternion norm " + std::to_string(q.norm()) + " is not 1");
  }
  return StampedPose{v[0], SE3(q, Eigen::Vector3d(v[1], v[2], v[3]))};
}

void checkWritable(const std::string& path, const std::vector<StampedPose>& poses) {
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const SE3& pose = poses[i].pose;
    const bool finite = std::isfinite(poses[i].t) && pose.translation().allFinite() &&
                        pose.quaternion().coeffs().allFinite();
    if (!finite) throw Error(path, "pose " + std::to_string(i), "not finite");
    if (i > 0 && !(poses[i].t > poses[i - 1].t)) {
      throw Error(path, "pose " + std::to_string(i), "time is not after the previous pose's");
    }
  }
}

}  // namespace

std::vector<StampedPose> readTum(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path, "", "cannot open file");
  std::vector<StampedPose> poses;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::vector<std::string_view> fields = splitOnWhitespace(line);
    if (fields.empty() || fields.front().front() == '#') continue;
    StampedPose pose = parseLine(fields, path, line_number);
    if (!poses.empty() && !(pose.t > poses.back().t)) {
      throw Error(path, lineLocation(line_number), "time is not after the previous line's");
    }
    poses.push_back(pose);
  }
  if (in.bad()) throw Error(path, "", "read error");
  return poses;
}

void writeTum(const std::string& path, const std::vector<StampedPose>& poses,
              const std::string& header_comment) {
  checkWritable(path, poses);
  // Unique per process, so two writers of the same path never share a temporary.
  const std::string tmp_path = path + ".tmp." + std::to_string(::getpid());
  std::FILE* file = std::fopen(tmp_path.c_str(), "w");
  if (!file) throw Error(path, "", "cannot create " + tmp_path + ": " + std::strerror(errno));
  bool ok = true;
  if (!header_comment.empty()) ok = std::fprintf(file, "# %s\n", header_comment.c_str()) > 0;
  for (const StampedPose& stamped : poses) {
    if (!ok) break;
    const Eigen::Vector3d& t = stamped.pose.translation();
    const Eigen::Quaterniond& q = stamped.pose.quaternion();
    ok = std::fprintf(file, "%.9f %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", stamped.t, t.x(), t.y(),
                      t.z(), q.x(), q.y(), q.z(), q.w()) > 0;
  }
  // fsync so that a crash after the rename cannot leave an empty file in place of the old one.
  ok = ok && std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  ok = (std::fclose(file) == 0) && ok;
  std::error_code ec;
  if (ok) std::filesystem::rename(tmp_path, path, ec);
  if (!ok || ec) {
    std::filesystem::remove(tmp_path, ec);
    throw Error(path, "", "cannot write file");
  }
}

}  // namespace mvp
