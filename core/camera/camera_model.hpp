#pragma once
// One interface for every camera model of the rig. Points are in the camera frame (z along the optical
// axis); bearings are unit vectors. Models must stay valid past 90 degrees off-axis (the Hilti lenses
// see about 100 degrees), so nothing here assumes z > 0.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace mvp {

class CameraModel {
 public:
  virtual ~CameraModel() = default;

  // Pixel of a 3D point (any positive scale along the ray). Returns false when the point is outside the
  // model's valid field of view (it then leaves `uv`/`jacobian` unspecified). `jacobian` is d(uv)/d(p).
  virtual bool project(const Eigen::Vector3d& p_cam, Eigen::Vector2d* uv,
                       Eigen::Matrix<double, 2, 3>* jacobian = nullptr) const = 0;

  // Unit bearing of a pixel. Returns false when the pixel has no valid ray (outside the model's range).
  virtual bool unproject(const Eigen::Vector2d& uv, Eigen::Vector3d* bearing) const = 0;

  // Largest angle between a ray and the optical axis that the model represents faithfully, radians.
  virtual double maxIncidenceAngle() const = 0;

  // True when the ray to p_cam lies within maxIncidenceAngle() and projects inside the image.
  bool inFieldOfView(const Eigen::Vector3d& p_cam) const;

  virtual std::string modelName() const = 0;
  // The intrinsic parameters in the model's own order (for logs and the effective config).
  virtual std::vector<double> parameters() const = 0;
  virtual std::unique_ptr<CameraModel> clone() const = 0;

  int width() const { return width_; }
  int height() const { return height_; }

 protected:
  CameraModel(int width, int height) : width_(width), height_(height) {}

 private:
  int width_;
  int height_;
};

}  // namespace mvp
