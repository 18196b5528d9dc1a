#include "factors/config_reading.hpp"

#include <cmath>
#include <limits>

namespace mvp::factor_config {

SE3 pose(const ConfigNode& node, const std::string& key) {
  const ConfigNode child = node.child(key);
  const Eigen::Vector4d q = vector<4>(child, "q");
  const Eigen::Vector3d t = vector<3>(child, "t");
  if (!q.allFinite() || !t.allFinite()) child.fail("", "pose is not finite");
  if (!(q.norm() > 1e-9)) child.fail("q", "quaternion is zero");
  return SE3(Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized(), t);
}

double sigma(const ConfigNode& node, const std::string& key) {
  return node.getInRange<double>(key, 1e-15, std::numeric_limits<double>::max());
}

double sigma(const ConfigNode& node, const std::string& key, double fallback) {
  return node.getInRange<double>(key, fallback, 1e-15, std::numeric_limits<double>::max());
}

}  // namespace mvp::factor_config
