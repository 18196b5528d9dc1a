#include "sim/embree_scene.hpp"

#include <string>

#include "core/error.hpp"

namespace mvp::sim {
namespace {

void embreeError(void*, RTCError code, const char* message) {
  throw Error("embree", "", "error " + std::to_string(static_cast<int>(code)) + ": " + (message ? message : ""));
}

}  // namespace

EmbreeScene::EmbreeScene(const SiteModel& model) {
  if (model.triangles.empty()) throw Error("site renderer", "", "the site has no geometry");
  device_ = rtcNewDevice("threads=1");
  if (!device_) throw Error("embree", "", "cannot create a device");
  rtcSetDeviceErrorFunction(device_, embreeError, nullptr);
  scene_ = rtcNewScene(device_);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), model.vertices.size()));
  for (std::size_t i = 0; i < model.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) vertices[3 * i + k] = model.vertices[i][k];
  }
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), model.triangles.size()));
  for (std::size_t i = 0; i < model.triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) indices[3 * i + k] = static_cast<unsigned>(model.triangles[i][k]);
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene_);
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

bool EmbreeScene::occluded(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double end_margin) const {
  const Eigen::Vector3d d = to - from;
  const double length = d.norm();
  if (length <= end_margin) return false;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  ray.org_x = static_cast<float>(from.x());
  ray.org_y = static_cast<float>(from.y());
  ray.org_z = static_cast<float>(from.z());
  ray.dir_x = static_cast<float>(d.x() / length);
  ray.dir_y = static_cast<float>(d.y() / length);
  ray.dir_z = static_cast<float>(d.z() / length);
  ray.tnear = 0.0f;
  ray.tfar = static_cast<float>(length - end_margin);
  ray.mask = 0xffffffffu;
  ray.flags = 0;
  ray.time = 0.0f;
  rtcOccluded1(scene_, &context, &ray);
  return ray.tfar < 0;  // Embree sets tfar to -inf on a hit
}

}  // namespace mvp::sim
