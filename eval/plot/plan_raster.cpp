#include "eval/plot/plan_raster.hpp"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/config/yaml_file.hpp"
#include "core/error.hpp"

namespace mvp::eval {

PlanRaster loadPlanRaster(const std::string& png_path, const std::string& yaml_path) {
  PlanRaster plan;
  plan.image = cv::imread(png_path, cv::IMREAD_GRAYSCALE);
  if (plan.image.empty()) throw Error(png_path, "", "cannot read the floor-plan image");
  std::error_code ec;
  if (yaml_path.empty() || !std::filesystem::exists(yaml_path, ec)) return plan;
  const YAML::Node sidecar = loadYamlFile(yaml_path);
  try {
    if (sidecar["resolution"]) plan.resolution_m = sidecar["resolution"].as<double>();
    if (sidecar["origin"]) {
      const YAML::Node origin = sidecar["origin"];
      if (!origin.IsSequence() || origin.size() < 2) throw Error(yaml_path, "key origin", "expected [x, y]");
      plan.origin = Eigen::Vector2d(origin[0].as<double>(), origin[1].as<double>());
    }
  } catch (const YAML::Exception& e) {
    throw Error(yaml_path, "", std::string("resolution/origin: ") + e.what());
  }
  if (!(plan.resolution_m > 0.0)) throw Error(yaml_path, "key resolution", "must be positive");
  return plan;
}

}  // namespace mvp::eval
