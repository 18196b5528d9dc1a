#include "core/io/hilti_init_poses.hpp"

#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace mvp {

std::vector<HiltiInitPose> readHiltiInitPoses(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path, "", "cannot open file");
  std::vector<HiltiInitPose> rows;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream stream(line);
    for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
    if (fields.size() != 10) {
      throw Error(path, lineLocation(number), "expected 10 comma-separated fields, got " + std::to_string(fields.size()));
    }
    double v[8];
    for (int i = 0; i < 8; ++i) {
      std::size_t used = 0;
      try {
        v[i] = std::stod(fields[2 + i], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0) throw Error(path, lineLocation(number), "field " + std::to_string(3 + i) + " is not a number");
    }
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 1e-3) throw Error(path, lineLocation(number), "quaternion is not unit");
    rows.push_back({fields[0], fields[1], {v[0], SE3(q.normalized(), Eigen::Vector3d(v[1], v[2], v[3]))}});
  }
  return rows;
}

HiltiInitPose findHiltiInitPose(const std::string& path, const std::string& sequence) {
  const std::vector<HiltiInitPose> rows = readHiltiInitPoses(path);
  std::string known;
  for (const HiltiInitPose& row : rows) {
    if (row.sequence == sequence) return row;
    known += (known.empty() ? "" : ", ") + row.sequence;
  }
  throw Error(path, "", "no initial pose for sequence '" + sequence + "'; known: " + known);
}

}  // namespace mvp
