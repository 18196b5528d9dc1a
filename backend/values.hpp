#pragma once
// The current estimate of every variable, keyed by typed keys. Each variable's numbers live in their own
// heap block that never moves while the variable exists, so the ceres::Problem can point at them directly
// and inserting more variables never invalidates those pointers.
#include <Eigen/Core>
#include <memory>
#include <unordered_map>
#include <vector>

#include "core/geometry/se3.hpp"
#include "core/imu_strapdown.hpp"
#include "core/variables/key.hpp"
#include "core/variables/variable_type.hpp"
#include "core/variables/vertical_plane.hpp"

namespace mvp {

class Values {
 public:
  Values() = default;
  Values(const Values& other);
  Values& operator=(const Values& other);
  Values(Values&&) = default;
  Values& operator=(Values&&) = default;

  // Generic insert of `type.ambient_size` numbers; throws mvp::Error when the key exists.
  void insert(Key key, const VariableType& type, const double* data);
  void insert(Key key, const VariableType& type, const Eigen::VectorXd& data);

  // Typed inserts. A pose is pose3 (6-DoF) unless `four_dof`, the same storage with the yaw+translation
  // manifold.
  void insertPose(Key key, const SE3& pose, bool four_dof = false);
  void insertVelocity(Key key, const Eigen::Vector3d& v);
  void insertBias(Key key, const ImuBias& bias);
  void insertPoint(Key key, const Eigen::Vector3d& p);
  void insertVerticalPlane(Key key, const VerticalPlane& plane);
  void insertGravityDirection(Key key, const Eigen::Vector3d& direction);
  void insertScale(Key key, double scale);

  bool contains(Key key) const { return entries_.count(key) > 0; }
  std::size_t size() const { return entries_.size(); }
  std::vector<Key> keys() const;  // sorted
  void erase(Key key);

  const VariableType& type(Key key) const;
  double* data(Key key);
  const double* data(Key key) const;

  // Typed reads (throw mvp::Error on a missing key or a variable of another type) and updates.
  SE3 pose(Key key) const;
  void setPose(Key key, const SE3& pose);
  Eigen::Vector3d velocity(Key key) const;
  void setVelocity(Key key, const Eigen::Vector3d& v);
  ImuBias bias(Key key) const;
  void setBias(Key key, const ImuBias& bias);
  Eigen::Vector3d point(Key key) const;
  void setPoint(Key key, const Eigen::Vector3d& p);
  VerticalPlane verticalPlane(Key key) const;
  Eigen::Vector3d gravityDirection(Key key) const;
  double scale(Key key) const;

 private:
  struct Entry {
    const VariableType* type = nullptr;
    std::unique_ptr<double[]> data;
  };
  const Entry& entry(Key key) const;
  const Entry& entryOf(Key key, std::initializer_list<const VariableType*> allowed) const;

  std::unordered_map<Key, Entry> entries_;
};

}  // namespace mvp
