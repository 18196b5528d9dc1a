#pragma once
// What a variable is to the optimizer: its stored (ambient) size, its tangent size and the manifold that
// moves it. Types are named so graphs can be written in YAML; the built-in ones are below.
#include <ceres/manifold.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mvp {

struct VariableType {
  std::string name;
  int ambient_size = 0;
  int tangent_size = 0;
  // Null for Euclidean variables (ambient == tangent). A type whose sizes differ must have one; the
  // optimizer rejects it otherwise.
  std::function<std::unique_ptr<ceres::Manifold>()> make_manifold;

  bool isEuclidean() const { return !make_manifold && ambient_size == tangent_size; }
};

namespace variable_types {
// SE3 pose, storage [qx qy qz qw tx ty tz], tangent [phi; rho] (right perturbation, see pose3_manifold.hpp).
const VariableType& pose3();
// The same storage moved only in yaw and translation (roll and pitch fixed by gravity).
const VariableType& pose4dof();
const VariableType& velocity();          // [vx vy vz], world frame
const VariableType& bias();              // [bg; ba]
const VariableType& point();             // [x y z], world frame
const VariableType& verticalPlane();     // [azimuth, signed distance]
const VariableType& infinitePlane();     // [nx ny nz d], unit normal
const VariableType& gravityDirection();  // unit vector
const VariableType& scale();             // positive scalar, moved in log space

// The built-in types by name ("pose3", "pose4dof", ...); throws mvp::Error listing them otherwise.
const VariableType& byName(const std::string& name);
std::vector<std::string> names();
}  // namespace variable_types

}  // namespace mvp
