#pragma once
// Robust loss of a factor: none (least squares), huber, cauchy or tukey with a scale in whitened units
// (e.g. huber 1.345 on a reprojection whitened by its pixel sigma).
#include <ceres/loss_function.h>

#include <memory>
#include <string>

#include "core/config/config.hpp"

namespace mvp {

struct RobustLoss {
  enum class Kind { kNone, kHuber, kCauchy, kTukey };
  Kind kind = Kind::kNone;
  double scale = 1.0;

  static RobustLoss none() { return {}; }
  static RobustLoss huber(double scale) { return {Kind::kHuber, scale}; }
  static RobustLoss cauchy(double scale) { return {Kind::kCauchy, scale}; }
  static RobustLoss tukey(double scale) { return {Kind::kTukey, scale}; }
  // {type: none|huber|cauchy|tukey, scale: positive number (required unless none)}.
  static RobustLoss fromConfig(const ConfigNode& node);

  std::unique_ptr<ceres::LossFunction> make() const;
  std::string name() const;
};

}  // namespace mvp
