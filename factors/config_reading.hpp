#pragma once
// Small readers shared by the factor plugins' configure(): fixed-size vectors, poses and the
// "sigma or information" noise blocks, with the ConfigNode's checked errors.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/geometry/se3.hpp"

namespace mvp::factor_config {

template <int N>
Eigen::Matrix<double, N, 1> vector(const ConfigNode& node, const std::string& key) {
  const auto values = node.get<std::vector<double>>(key);
  if (static_cast<int>(values.size()) != N) {
    node.fail(key, "expected " + std::to_string(N) + " numbers, got " + std::to_string(values.size()));
  }
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(values.data());
}

template <int N>
Eigen::Matrix<double, N, 1> vector(const ConfigNode& node, const std::string& key,
                                   const Eigen::Matrix<double, N, 1>& fallback) {
  return node.has(key) ? vector<N>(node, key) : fallback;
}

// A pose written {q: [qx, qy, qz, qw], t: [x, y, z]} (the quaternion is normalized; zero is an error).
SE3 pose(const ConfigNode& node, const std::string& key);

// A positive standard deviation.
double sigma(const ConfigNode& node, const std::string& key);
double sigma(const ConfigNode& node, const std::string& key, double fallback);

}  // namespace mvp::factor_config
