#include "sim/site_renderer.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "core/error.hpp"
#include "sim/label_noise.hpp"
#include "sim/procedural_noise.hpp"
#include "sim/semantic_classes.hpp"

namespace mvp::sim {
namespace {

// Per camera: the bearing of every valid pixel (unprojected once) and its vignetting factor.
struct CameraRays {
  int width = 0;
  int height = 0;
  std::vector<Eigen::Vector3f> bearings;   // row-major, zero for masked pixels
  std::vector<float> vignette;             // 0 for masked pixels
};

CameraRays precomputeRays(const RigCamera& camera, double vignetting) {
  CameraRays rays;
  rays.width = camera.model->width();
  rays.height = camera.model->height();
  rays.bearings.assign(static_cast<std::size_t>(rays.width) * rays.height, Eigen::Vector3f::Zero());
  rays.vignette.assign(rays.bearings.size(), 0.0f);
  const double max_angle = camera.model->maxIncidenceAngle();
  for (int v = 0; v < rays.height; ++v) {
    for (int u = 0; u < rays.width; ++u) {
      if (!camera.valid_mask.empty() && camera.valid_mask.at<unsigned char>(v, u) == 0) continue;
      Eigen::Vector3d bearing;
      if (!camera.model->unproject({u, v}, &bearing)) continue;
      const std::size_t i = static_cast<std::size_t>(v) * rays.width + u;
      rays.bearings[i] = bearing.cast<float>();
      const double theta = std::acos(std::clamp(bearing.z(), -1.0, 1.0)) / max_angle;
      rays.vignette[i] = static_cast<float>(1.0 - vignetting * theta * theta);
    }
  }
  return rays;
}

void embreeError(void*, RTCError code, const char* message) {
  throw Error("embree", "", "error " + std::to_string(static_cast<int>(code)) + ": " + (message ? message : ""));
}

}  // namespace

struct SiteRenderer::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<TriangleTag> tags;
  std::size_t wall_run_count = 0;
  std::vector<CameraRays> cameras;
  SiteAppearance appearance;
  AppearanceParams params;
  RenderOptions options;
  std::uint64_t seed;

  Impl(const AppearanceParams& p, std::uint64_t s, double floor_z, double ceiling_z, const RenderOptions& o)
      : appearance(p, s, floor_z, ceiling_z), params(p), options(o), seed(s) {}
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  // Radiance, label, hit height and depth of one ray; false when it hits nothing.
  bool trace(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float* radiance, std::uint8_t* label,
             float* depth, int* wall_run) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh;
    rh.ray.org_x = origin.x();
    rh.ray.org_y = origin.y();
    rh.ray.org_z = origin.z();
    rh.ray.dir_x = direction.x();
    rh.ray.dir_y = direction.y();
    rh.ray.dir_z = direction.z();
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.mask = 0xffffffffu;
    rh.ray.flags = 0;
    rh.ray.time = 0.0f;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    const TriangleTag& tag = tags[rh.hit.primID];
    Eigen::Vector3d n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    n.normalize();
    if (n.dot(direction.cast<double>()) > 0) n = -n;
    const Eigen::Vector3d p = (origin + rh.ray.tfar * direction).cast<double>();
    *radiance = appearance.radiance(p, n, tag);
    *label = coco::labelOf(tag.surface);
    *depth = rh.ray.tfar;
    *wall_run = tag.wall_run;
    return true;
  }
};

SiteRenderer::SiteRenderer(const SiteModel& model, const std::vector<RigCamera>& cameras,
                           const AppearanceParams& appearance, std::uint64_t seed, const RenderOptions& options)
    : impl_(std::make_unique<Impl>(appearance, seed, model.floor_z, model.ceiling_z, options)) {
  if (model.triangles.empty()) throw Error("site renderer", "", "the site has no geometry");
  impl_->device = rtcNewDevice("threads=1");
  if (!impl_->device) throw Error("embree", "", "cannot create a device");
  rtcSetDeviceErrorFunction(impl_->device, embreeError, nullptr);
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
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
  rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl_->scene);
  impl_->tags = model.tags;
  impl_->wall_run_count = model.wall_runs.size();
  for (const RigCamera& camera : cameras) impl_->cameras.push_back(precomputeRays(camera, appearance.vignetting));
}

SiteRenderer::~SiteRenderer() = default;

RenderedView SiteRenderer::render(std::size_t camera_index, const SE3& T_world_cam, std::uint64_t frame_seed,
                                  const SE3* T_world_cam_end) const {
  const Impl& impl = *impl_;
  if (camera_index >= impl.cameras.size()) throw Error("site renderer", "", "no such camera");
  const CameraRays& rays = impl.cameras[camera_index];
  const int width = rays.width;
  const int height = rays.height;
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  std::vector<float> radiance(pixels, 0.0f);
  std::vector<float> depth(pixels, 0.0f);
  cv::Mat labels(height, width, CV_8UC1, cv::Scalar(coco::kVoid));

  // Motion blur averages sub-exposures along the pose change (linear in translation, slerp in rotation).
  const int sub_samples = (T_world_cam_end && impl.params.motion_blur_exposure_s > 0) ? 4 : 1;
  std::vector<Eigen::Matrix3f> rotations;
  std::vector<Eigen::Vector3f> origins;
  for (int k = 0; k < sub_samples; ++k) {
    const double a = sub_samples == 1 ? 0.0 : static_cast<double>(k) / (sub_samples - 1);
    const Eigen::Quaterniond q = sub_samples == 1 ? T_world_cam.quaternion()
                                                  : T_world_cam.quaternion().slerp(a, T_world_cam_end->quaternion());
    const Eigen::Vector3d t = sub_samples == 1 ? T_world_cam.translation()
                                               : (1 - a) * T_world_cam.translation() + a * T_world_cam_end->translation();
    rotations.push_back(q.toRotationMatrix().cast<float>());
    origins.push_back(t.cast<float>());
  }

  const int thread_count = std::max(1, impl.options.threads > 0 ? impl.options.threads
                                                                : static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<std::vector<int>> run_pixels(static_cast<std::size_t>(thread_count),
                                           std::vector<int>(impl.wall_run_count, 0));
  const auto work = [&](int worker) {
    std::vector<int>& counts = run_pixels[static_cast<std::size_t>(worker)];
    // Interleaved rows balance the load (the image circle is wider in the middle rows).
    for (int v = worker; v < height; v += thread_count) {
      auto* label_row = labels.ptr<std::uint8_t>(v);
      for (int u = 0; u < width; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * width + u;
        if (rays.vignette[i] <= 0.0f) continue;
        float sum = 0.0f;
        for (int k = 0; k < sub_samples; ++k) {
          float r = 0.0f;
          float d = 0.0f;
          std::uint8_t l = coco::kVoid;
          int run = -1;
          if (!impl.trace(origins[k], rotations[k] * rays.bearings[i], &r, &l, &d, &run)) continue;
          sum += r;
          if (k == 0) {
            label_row[u] = l;
            depth[i] = d;
            if (run >= 0 && d >= impl.options.visibility_min_depth_m && d <= impl.options.visibility_max_depth_m) {
              ++counts[static_cast<std::size_t>(run)];
            }
          }
        }
        radiance[i] = rays.vignette[i] * sum / static_cast<float>(sub_samples);
      }
    }
  };
  std::vector<std::thread> workers;
  for (int w = 1; w < thread_count; ++w) workers.emplace_back(work, w);
  work(0);
  for (auto& worker : workers) worker.join();

  // Auto exposure: the camera partly compensates the scene brightness (as the real one does), so dark
  // and bright areas stay different but neither saturates.
  double total = 0;
  std::size_t valid = 0;
  for (std::size_t i = 0; i < pixels; ++i) {
    if (rays.vignette[i] > 0.0f) {
      total += radiance[i];
      ++valid;
    }
  }
  const double mean = valid ? std::max(1e-3, total / static_cast<double>(valid)) : 1.0;
  const double gain = 255.0 * 0.42 / mean * std::pow(mean / 0.42, 0.4);

  RenderedView view;
  view.image = cv::Mat(height, width, CV_8UC1, cv::Scalar(0));
  const std::uint64_t noise_seed = mix64(impl.seed ^ mix64(frame_seed * 2 + camera_index));
  for (int v = 0; v < height; ++v) {
    auto* row = view.image.ptr<std::uint8_t>(v);
    for (int u = 0; u < width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      if (rays.vignette[i] <= 0.0f) continue;
      const double level = gain * radiance[i];
      const double sigma = std::sqrt(impl.params.noise_sigma * impl.params.noise_sigma + impl.params.shot_noise * level);
      const double noisy = level + sigma * gaussianFromHash(hash3(noise_seed, u, v, 7));
      row[u] = static_cast<std::uint8_t>(std::clamp(std::lround(noisy), 0L, 255L));
    }
  }
  if (impl.params.labels) {
    view.labels = labels;
    applyLabelNoise(impl.params.label_noise, noise_seed, &view.labels);
  }
  view.wall_run_pixels.assign(impl.wall_run_count, 0);
  for (const auto& counts : run_pixels) {
    for (std::size_t r = 0; r < counts.size(); ++r) view.wall_run_pixels[r] += counts[r];
  }
  return view;
}

}  // namespace mvp::sim
