#pragma once
// Creates a camera model from Kalibr's names and parameter lists (camchain YAML fields camera_model,
// distortion_model, intrinsics, distortion_coeffs, resolution).
#include <memory>
#include <string>
#include <vector>

#include "core/camera/camera_model.hpp"

namespace mvp {

// Supported: ("pinhole", "equidistant") -> KannalaBrandt; ("pinhole", "radtan" | "radial-tangential")
// -> PinholeRadtan; ("pinhole", "none") -> PinholeRadtan without distortion. Throws mvp::Error (source
// "camera model") on unknown names, wrong parameter counts or invalid values; callers add the file.
std::unique_ptr<CameraModel> makeCameraModel(const std::string& camera_model, const std::string& distortion_model,
                                             const std::vector<double>& intrinsics,
                                             const std::vector<double>& distortion, int width, int height);

}  // namespace mvp
