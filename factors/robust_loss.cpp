#include "factors/robust_loss.hpp"

#include <limits>

namespace mvp {

RobustLoss RobustLoss::fromConfig(const ConfigNode& node) {
  const std::string type = node.get<std::string>("type");
  if (type == "none") return none();
  const double scale = node.getInRange<double>("scale", 1e-12, std::numeric_limits<double>::max());
  if (type == "huber") return huber(scale);
  if (type == "cauchy") return cauchy(scale);
  if (type == "tukey") return tukey(scale);
  node.fail("type", "unknown loss '" + type + "'; known: none, huber, cauchy, tukey");
}

std::unique_ptr<ceres::LossFunction> RobustLoss::make() const {
  switch (kind) {
    case Kind::kNone: return nullptr;
    case Kind::kHuber: return std::make_unique<ceres::HuberLoss>(scale);
    case Kind::kCauchy: return std::make_unique<ceres::CauchyLoss>(scale);
    case Kind::kTukey: return std::make_unique<ceres::TukeyLoss>(scale);
  }
  return nullptr;
}

std::string RobustLoss::name() const {
  switch (kind) {
    case Kind::kNone: return "none";
    case Kind::kHuber: return "huber";
    case Kind::kCauchy: return "cauchy";
    case Kind::kTukey: return "tukey";
  }
  return "none";
}

}  // namespace mvp
