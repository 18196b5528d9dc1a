#pragma once
// faces.json (ARCHITECTURE.md): {"frame": "plan", "registration": {...} (when registered), "faces": [...]}.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "floorplan/wall_face.hpp"

namespace mvp {

struct RegistrationSummary {
  double dx_m = 0.0;
  double dy_m = 0.0;
  double dyaw_deg = 0.0;
  double overlap = 0.0;  // fraction of CAD wall samples on raster wall pixels
};

nlohmann::json facesToJson(const std::vector<WallFace>& faces, const std::optional<RegistrationSummary>& registration);
// Reads the faces of a faces.json document; Error naming `source` on a malformed one.
std::vector<WallFace> facesFromJson(const nlohmann::json& doc, const std::string& source);

}  // namespace mvp
