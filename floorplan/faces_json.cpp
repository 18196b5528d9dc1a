#include "floorplan/faces_json.hpp"

#include "core/error.hpp"

namespace mvp {
namespace {

nlohmann::json point(const Eigen::Vector2d& p) { return nlohmann::json::array({p.x(), p.y()}); }

Eigen::Vector2d readPoint(const nlohmann::json& value, const std::string& source, const std::string& key) {
  if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number()) {
    throw Error(source, key, "expected [x, y]");
  }
  return {value[0].get<double>(), value[1].get<double>()};
}

}  // namespace

nlohmann::json facesToJson(const std::vector<WallFace>& faces, const std::optional<RegistrationSummary>& registration) {
  nlohmann::json doc;
  doc["frame"] = "plan";
  if (registration) {
    doc["registration"] = {{"dx_m", registration->dx_m},
                           {"dy_m", registration->dy_m},
                           {"dyaw_deg", registration->dyaw_deg},
                           {"overlap", registration->overlap}};
  }
  nlohmann::json list = nlohmann::json::array();
  for (const auto& face : faces) {
    list.push_back({{"id", face.id},
                    {"class", toString(face.wall_class)},
                    {"p0", point(face.p0)},
                    {"p1", point(face.p1)},
                    {"normal", point(face.normal)}});
  }
  doc["faces"] = std::move(list);
  return doc;
}

std::vector<WallFace> facesFromJson(const nlohmann::json& doc, const std::string& source) {
  if (!doc.is_object() || !doc.contains("faces") || !doc["faces"].is_array()) {
    throw Error(source, "faces", "expected an object with a \"faces\" list");
  }
  std::vector<WallFace> faces;
  for (std::size_t i = 0; i < doc["faces"].size(); ++i) {
    const auto& item = doc["faces"][i];
    const std::string key = "faces[" + std::to_string(i) + "]";
    if (!item.is_object() || !item.contains("id") || !item["id"].is_number_integer() || !item.contains("class") ||
        !item["class"].is_string()) {
      throw Error(source, key, "a face needs an integer id and a class");
    }
    WallFace face;
    face.id = item["id"].get<int>();
    face.wall_class = wallClassFromString(item["class"].get<std::string>(), source + " " + key);
    face.p0 = readPoint(item.value("p0", nlohmann::json()), source, key + ".p0");
    face.p1 = readPoint(item.value("p1", nlohmann::json()), source, key + ".p1");
    face.normal = readPoint(item.value("normal", nlohmann::json()), source, key + ".normal");
    if (face.normal.norm() < 1e-9) throw Error(source, key + ".normal", "zero normal");
    face.normal.normalize();
    faces.push_back(face);
  }
  return faces;
}

}  // namespace mvp
