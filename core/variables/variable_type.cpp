#include "core/variables/variable_type.hpp"

#include <ceres/product_manifold.h>
#include <ceres/sphere_manifold.h>

#include "core/error.hpp"
#include "core/variables/pose3_manifold.hpp"
#include "core/variables/pose4dof_manifold.hpp"
#include "core/variables/scale_manifold.hpp"
#include "core/variables/vertical_plane.hpp"

namespace mvp::variable_types {
namespace {

template <typename M>
std::function<std::unique_ptr<ceres::Manifold>()> maker() {
  return [] { return std::make_unique<M>(); };
}

// Unit normal on the sphere times the distance on the line.
using InfinitePlaneManifold = ceres::ProductManifold<ceres::SphereManifold<3>, ceres::EuclideanManifold<1>>;

const std::vector<const VariableType*>& all() {
  static const std::vector<const VariableType*> types = {
      &pose3(), &pose4dof(), &velocity(), &bias(), &point(), &verticalPlane(), &infinitePlane(),
      &gravityDirection(), &scale()};
  return types;
}

}  // namespace

const VariableType& pose3() {
  static const VariableType type{"pose3", 7, 6, maker<Pose3Manifold>()};
  return type;
}
const VariableType& pose4dof() {
  static const VariableType type{"pose4dof", 7, 4, maker<Pose4DofManifold>()};
  return type;
}
const VariableType& velocity() {
  static const VariableType type{"velocity", 3, 3, nullptr};
  return type;
}
const VariableType& bias() {
  static const VariableType type{"bias", 6, 6, nullptr};
  return type;
}
const VariableType& point() {
  static const VariableType type{"point", 3, 3, nullptr};
  return type;
}
const VariableType& verticalPlane() {
  static const VariableType type{"vertical_plane", 2, 2, maker<VerticalPlaneManifold>()};
  return type;
}
const VariableType& infinitePlane() {
  static const VariableType type{"infinite_plane", 4, 3, maker<InfinitePlaneManifold>()};
  return type;
}
const VariableType& gravityDirection() {
  static const VariableType type{"gravity_direction", 3, 2, maker<ceres::SphereManifold<3>>()};
  return type;
}
const VariableType& scale() {
  static const VariableType type{"scale", 1, 1, maker<ScaleManifold>()};
  return type;
}

const VariableType& byName(const std::string& name) {
  for (const VariableType* type : all()) {
    if (type->name == name) return *type;
  }
  std::string known;
  for (const std::string& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw Error("variable types", "", "unknown variable type '" + name + "'; known: " + known);
}

std::vector<std::string> names() {
  std::vector<std::string> result;
  for (const VariableType* type : all()) result.push_back(type->name);
  return result;
}

}  // namespace mvp::variable_types
