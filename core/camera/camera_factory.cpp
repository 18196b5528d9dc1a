#include "core/camera/camera_factory.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/camera/kannala_brandt.hpp"
#include "core/camera/pinhole_radtan.hpp"
#include "core/error.hpp"

namespace mvp {
namespace {

constexpr const char* kSupported =
    "supported: camera_model 'pinhole' with distortion_model 'equidistant' (k1 k2 k3 k4), "
    "'radtan' or 'radial-tangential' (k1 k2 p1 p2), or 'none' (no coefficients)";

[[noreturn]] void fail(const std::string& reason) { throw Error("camera model", "", reason + "; " + kSupported); }

std::array<double, 4> fourValues(const std::vector<double>& values, const std::string& what) {
  if (values.size() != 4) {
    fail(what + " must have 4 values, got " + std::to_string(values.size()));
  }
  if (!std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); })) {
    fail(what + " contains a value that is not finite");
  }
  return {values[0], values[1], values[2], values[3]};
}

std::array<double, 4> pinholeIntrinsics(const std::vector<double>& intrinsics) {
  const std::array<double, 4> fx_fy_cx_cy = fourValues(intrinsics, "pinhole intrinsics [fx, fy, cx, cy]");
  if (!(fx_fy_cx_cy[0] > 0.0 && fx_fy_cx_cy[1] > 0.0)) fail("focal lengths fx and fy must be positive");
  return fx_fy_cx_cy;
}

}  // namespace

std::unique_ptr<CameraModel> makeCameraModel(const std::string& camera_model, const std::string& distortion_model,
                                             const std::vector<double>& intrinsics,
                                             const std::vector<double>& distortion, int width, int height) {
  if (camera_model != "pinhole") fail("unknown camera_model '" + camera_model + "'");
  if (width <= 0 || height <= 0) {
    fail("resolution must be positive, got " + std::to_string(width) + " x " + std::to_string(height));
  }
  const std::array<double, 4> fx_fy_cx_cy = pinholeIntrinsics(intrinsics);

  if (distortion_model == "equidistant") {
    return std::make_unique<KannalaBrandt>(width, height, fx_fy_cx_cy,
                                           fourValues(distortion, "equidistant distortion [k1, k2, k3, k4]"));
  }
  if (distortion_model == "radtan" || distortion_model == "radial-tangential") {
    return std::make_unique<PinholeRadtan>(width, height, fx_fy_cx_cy,
                                           fourValues(distortion, "radtan distortion [k1, k2, p1, p2]"));
  }
  if (distortion_model == "none") {
    // Some writers list zeros for "none"; anything else would be silently ignored, so it is an error.
    if (!std::all_of(distortion.begin(), distortion.end(), [](double v) { return v == 0.0; })) {
      fail("distortion_model 'none' takes no coefficients, got " + std::to_string(distortion.size()) +
           " that are not all zero");
    }
    return std::make_unique<PinholeRadtan>(width, height, fx_fy_cx_cy, std::array<double, 4>{0.0, 0.0, 0.0, 0.0});
  }
  fail("unknown distortion_model '" + distortion_model + "' for camera_model 'pinhole'");
}

}  // namespace mvp
