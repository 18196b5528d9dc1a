#include "backend/values.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/variables/pose3_manifold.hpp"

namespace mvp {

Values::Values(const Values& other) { *this = other; }

Values& Values::operator=(const Values& other) {
  if (this == &other) return *this;
  entries_.clear();
  for (const auto& [key, e] : other.entries_) insert(key, *e.type, e.data.get());
  return *this;
}

void Values::insert(Key key, const VariableType& type, const double* data) {
  if (contains(key)) throw Error("values", key.str(), "variable " + key.str() + " already exists");
  if (type.ambient_size <= 0) {
    throw Error("values", key.str(), "variable type '" + type.name + "' has no size");
  }
  Entry e;
  e.type = &type;
  e.data = std::make_unique<double[]>(type.ambient_size);
  std::copy(data, data + type.ambient_size, e.data.get());
  entries_.emplace(key, std::move(e));
}

void Values::insert(Key key, const VariableType& type, const Eigen::VectorXd& data) {
  if (data.size() != type.ambient_size) {
    throw Error("values", key.str(),
                "type '" + type.name + "' stores " + std::to_string(type.ambient_size) + " numbers, got " +
                    std::to_string(data.size()));
  }
  insert(key, type, data.data());
}

void Values::insertPose(Key key, const SE3& pose, bool four_dof) {
  double storage[kPoseAmbientSize];
  poseToStorage(pose, storage);
  insert(key, four_dof ? variable_types::pose4dof() : variable_types::pose3(), storage);
}

void Values::insertVelocity(Key key, const Eigen::Vector3d& v) { insert(key, variable_types::velocity(), v.data()); }

void Values::insertBias(Key key, const ImuBias& bias) {
  double storage[6];
  Eigen::Map<Eigen::Vector3d>(storage + 0) = bias.gyro;
  Eigen::Map<Eigen::Vector3d>(storage + 3) = bias.accel;
  insert(key, variable_types::bias(), storage);
}

void Values::insertPoint(Key key, const Eigen::Vector3d& p) { insert(key, variable_types::point(), p.data()); }

void Values::insertVerticalPlane(Key key, const VerticalPlane& plane) {
  const double storage[2] = {plane.azimuth, plane.distance};
  insert(key, variable_types::verticalPlane(), storage);
}

void Values::insertGravityDirection(Key key, const Eigen::Vector3d& direction) {
  if (!(direction.norm() > 0.0)) throw Error("values", key.str(), "gravity direction is zero");
  const Eigen::Vector3d unit = direction.normalized();
  insert(key, variable_types::gravityDirection(), unit.data());
}

void Values::insertScale(Key key, double scale) {
  if (!(scale > 0.0)) throw Error("values", key.str(), "scale must be positive");
  insert(key, variable_types::scale(), &scale);
}

std::vector<Key> Values::keys() const {
  std::vector<Key> result;
  result.reserve(entries_.size());
  for (const auto& [key, e] : entries_) result.push_back(key);
  std::sort(result.begin(), result.end());
  return result;
}

void Values::erase(Key key) {
  if (entries_.erase(key) == 0) throw Error("values", key.str(), "variable " + key.str() + " does not exist");
}

const Values::Entry& Values::entry(Key key) const {
  const auto it = entries_.find(key);
  if (it == entries_.end()) throw Error("values", key.str(), "variable " + key.str() + " does not exist");
  return it->second;
}

const Values::Entry& Values::entryOf(Key key, std::initializer_list<const VariableType*> allowed) const {
  const Entry& e = entry(key);
  for (const VariableType* type : allowed) {
    if (e.type == type) return e;
  }
  throw Error("values", key.str(),
              "variable " + key.str() + " is a '" + e.type->name + "', not a '" + (*allowed.begin())->name + "'");
}

const VariableType& Values::type(Key key) const { return *entry(key).type; }
double* Values::data(Key key) { return entry(key).data.get(); }
const double* Values::data(Key key) const { return entry(key).data.get(); }

SE3 Values::pose(Key key) const {
  return poseFromStorage(entryOf(key, {&variable_types::pose3(), &variable_types::pose4dof()}).data.get());
}

void Values::setPose(Key key, const SE3& pose) {
  poseToStorage(pose, const_cast<double*>(entryOf(key, {&variable_types::pose3(), &variable_types::pose4dof()}).data.get()));
}

Eigen::Vector3d Values::velocity(Key key) const {
  return Eigen::Map<const Eigen::Vector3d>(entryOf(key, {&variable_types::velocity()}).data.get());
}

void Values::setVelocity(Key key, const Eigen::Vector3d& v) {
  Eigen::Map<Eigen::Vector3d>(const_cast<double*>(entryOf(key, {&variable_types::velocity()}).data.get())) = v;
}

ImuBias Values::bias(Key key) const {
  const double* d = entryOf(key, {&variable_types::bias()}).data.get();
  ImuBias bias;
  bias.gyro = Eigen::Map<const Eigen::Vector3d>(d);
  bias.accel = Eigen::Map<const Eigen::Vector3d>(d + 3);
  return bias;
}

void Values::setBias(Key key, const ImuBias& bias) {
  double* d = const_cast<double*>(entryOf(key, {&variable_types::bias()}).data.get());
  Eigen::Map<Eigen::Vector3d>(d + 0) = bias.gyro;
  Eigen::Map<Eigen::Vector3d>(d + 3) = bias.accel;
}

Eigen::Vector3d Values::point(Key key) const {
  return Eigen::Map<const Eigen::Vector3d>(entryOf(key, {&variable_types::point()}).data.get());
}

void Values::setPoint(Key key, const Eigen::Vector3d& p) {
  Eigen::Map<Eigen::Vector3d>(const_cast<double*>(entryOf(key, {&variable_types::point()}).data.get())) = p;
}

VerticalPlane Values::verticalPlane(Key key) const {
  const double* d = entryOf(key, {&variable_types::verticalPlane()}).data.get();
  return VerticalPlane{d[0], d[1]};
}

Eigen::Vector3d Values::gravityDirection(Key key) const {
  return Eigen::Map<const Eigen::Vector3d>(entryOf(key, {&variable_types::gravityDirection()}).data.get());
}

double Values::scale(Key key) const { return entryOf(key, {&variable_types::scale()}).data[0]; }

}  // namespace mvp
