#include "eval/wall_file.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/io/json_file.hpp"

namespace mvp::eval {
namespace {

using nlohmann::json;

// A normal within this of unit length is rounding in the writer; further off is a wrong vector.
constexpr double kNormalLengthTolerance = 1e-3;
constexpr double kMinimumSegmentLength_m = 1e-6;

class WallParser {
 public:
  explicit WallParser(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
    throw Error(path_, "key " + key, reason);
  }

  Eigen::Vector2d point(const json& object, const std::string& name, const std::string& key) const {
    if (!object.contains(name)) fail(key + "." + name, "missing");
    const json& value = object.at(name);
    if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number()) {
      fail(key + "." + name, "expected [x, y] (two numbers)");
    }
    const Eigen::Vector2d p(value[0].get<double>(), value[1].get<double>());
    if (!p.allFinite()) fail(key + "." + name, "not finite");
    return p;
  }

  std::string text(const json& object, const std::string& name, const std::string& key, bool required) const {
    if (!object.contains(name) || object.at(name).is_null()) {
      if (required) fail(key + "." + name, "missing");
      return {};
    }
    if (!object.at(name).is_string()) fail(key + "." + name, "expected a string");
    return object.at(name).get<std::string>();
  }

  WallFace face(const json& object, const std::string& key) const {
    if (!object.is_object()) fail(key, "expected an object");
    WallFace face;
    face.p0 = point(object, "p0", key);
    face.p1 = point(object, "p1", key);
    if ((face.p1 - face.p0).norm() < kMinimumSegmentLength_m) fail(key, "p0 and p1 coincide");
    if (object.contains("normal")) {
      face.normal = point(object, "normal", key);
      if (std::abs(face.normal.norm() - 1.0) > kNormalLengthTolerance) fail(key + ".normal", "not of unit length");
      face.normal.normalize();
    }
    face.face_class = text(object, "class", key, false);
    if (!face.face_class.empty() && face.face_class != "exterior" && face.face_class != "interior" &&
        face.face_class != "column") {
      fail(key + ".class", "'" + face.face_class + "' is not exterior, interior or column");
    }
    return face;
  }

  Wall wall(const json& object, const std::string& key, WallFileKind kind) const {
    if (!object.is_object()) fail(key, "expected an object");
    Wall wall;
    if (object.contains("id")) {
      const json& id = object.at("id");
      wall.id = id.is_string() ? id.get<std::string>() : id.dump();
    }
    wall.face = face(object, key);
    if (kind == WallFileKind::kDetected) {
      wall.state = text(object, "state", key, true);
      if (wall.state != "tentative" && wall.state != "confirmed" && wall.state != "rejected") {
        fail(key + ".state", "'" + wall.state + "' is not tentative, confirmed or rejected");
      }
    } else {
      if (!object.contains("visible") || !object.at("visible").is_boolean()) {
        fail(key + ".visible", "missing or not true/false");
      }
      wall.visible = object.at("visible").get<bool>();
      wall.state = text(object, "state", key, false);
    }
    if (object.contains("reference_stamp_s")) {
      const json& stamp = object.at("reference_stamp_s");
      if (!stamp.is_number() || !std::isfinite(stamp.get<double>())) fail(key + ".reference_stamp_s", "not a finite number");
      wall.reference_stamp_s = stamp.get<double>();
    }
    if (object.contains("plan_face") && !object.at("plan_face").is_null()) {
      wall.plan_face = face(object.at("plan_face"), key + ".plan_face");
    }
    return wall;
  }

 private:
  std::string path_;
};

}  // namespace

std::vector<Wall> readWallFile(const std::string& path, WallFileKind kind) {
  const json document = readJsonFile(path);
  const WallParser parser(path);
  if (!document.is_object() || !document.contains("walls") || !document.at("walls").is_array()) {
    parser.fail("walls", "missing, or not a list");
  }
  std::vector<Wall> walls;
  const json& entries = document.at("walls");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    walls.push_back(parser.wall(entries[i], "walls[" + std::to_string(i) + "]", kind));
  }
  return walls;
}

}  // namespace mvp::eval
