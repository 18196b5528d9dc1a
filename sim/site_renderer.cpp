#include "sim/site_renderer.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "core/error.hpp"
#include "sim/embree_scene.hpp"
#include "sim/label_noise.hpp"
#include "sim/parallel_for.hpp"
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
  std::vector<float> pixel_angle;          // angle between neighbouring pixels' bearings (rad)
  double centre_pixel_angle = 0.0;         // the same at the principal point (1 / focal length)
};

CameraRays precomputeRays(const RigCamera& camera, double vignetting) {
  CameraRays rays;
  rays.width = camera.model->width();
  rays.height = camera.model->height();
  rays.bearings.assign(static_cast<std::size_t>(rays.width) * rays.height, Eigen::Vector3f::Zero());
  rays.vignette.assign(rays.bearings.size(), 0.0f);
  rays.centre_pixel_angle = 1.0 / camera.model->parameters().front();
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
  // The footprint of a pixel grows with depth by this angle; it limits the texture detail.
  rays.pixel_angle.assign(rays.bearings.size(), 0.0f);
  for (int v = 0; v < rays.height; ++v) {
    for (int u = 0; u < rays.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * rays.width + u;
      const std::size_t neighbour = u + 1 < rays.width ? i + 1 : i - 1;
      if (rays.vignette[i] <= 0.0f || rays.vignette[neighbour] <= 0.0f) {
        rays.pixel_angle[i] = static_cast<float>(rays.centre_pixel_angle);
        continue;
      }
      rays.pixel_angle[i] = std::acos(std::clamp(rays.bearings[i].dot(rays.bearings[neighbour]), -1.0f, 1.0f));
    }
  }
  return rays;
}

// Sub-exposures enough that the view turns by about a pixel between two of them, so a fast turn smears
// the image rather than printing a few sharp copies of it; at least 4 (walking blurs by a few pixels) and
// at most 32 (ours: a 20 ms exposure of a 470 deg/s turn smears ~24 px at the demo's resolution).
int subExposures(const CameraRays& rays, const SE3& start, const SE3& end) {
  const double turn = Eigen::AngleAxisd(start.rotation().transpose() * end.rotation()).angle();
  return std::clamp(static_cast<int>(std::ceil(turn / rays.centre_pixel_angle)), 4, 32);
}

// The plan extent of the site's geometry.
Eigen::AlignedBox2d siteExtent(const SiteModel& model) {
  Eigen::AlignedBox2d box;
  for (const auto& v : model.vertices) box.extend(Eigen::Vector2d(v.x(), v.y()));
  return box;
}

}  // namespace

struct SiteRenderer::Impl {
  EmbreeScene scene;
  std::vector<TriangleTag> tags;
  std::size_t wall_run_count = 0;
  std::vector<CameraRays> cameras;
  SiteAppearance appearance;
  AppearanceParams params;
  RenderOptions options;
  std::uint64_t seed;

  Impl(const AppearanceParams& p, std::uint64_t s, const SiteModel& model, const RenderOptions& o)
      : scene(model),
        appearance(p, s, model.floor_z, model.ceiling_z, siteExtent(model)),
        params(p),
        options(o),
        seed(s) {}

  // One pixel's result of a ray packet.
  struct Hit {
    float radiance = 0.0f;
    float depth = 0.0f;
    std::uint8_t label = coco::kVoid;
    int wall_run = -1;
    bool valid = false;
  };

  // Traces the up to 16 rays of a 4x4 pixel tile (`lanes[k] < 0`: no ray) from `origin` along
  // `directions` in one Embree packet and shades every hit.
  void traceTile(const Eigen::Vector3f& origin, const Eigen::Vector3f* directions, const int* lanes,
                 const float* pixel_angle, Hit* hits) const {
    alignas(64) int valid[16];
    alignas(64) RTCRayHit16 rh;
    for (int k = 0; k < 16; ++k) {
      valid[k] = lanes[k] >= 0 ? -1 : 0;
      rh.ray.org_x[k] = origin.x();
      rh.ray.org_y[k] = origin.y();
      rh.ray.org_z[k] = origin.z();
      rh.ray.dir_x[k] = directions[k].x();
      rh.ray.dir_y[k] = directions[k].y();
      rh.ray.dir_z[k] = directions[k].z();
      rh.ray.tnear[k] = 0.0f;
      rh.ray.tfar[k] = std::numeric_limits<float>::infinity();
      rh.ray.mask[k] = 0xffffffffu;
      rh.ray.flags[k] = 0;
      rh.ray.time[k] = 0.0f;
      rh.ray.id[k] = static_cast<unsigned>(k);
      rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect16(valid, scene.handle(), &context, &rh);
    for (int k = 0; k < 16; ++k) {
      hits[k] = Hit{};
      if (lanes[k] < 0) continue;
      const Eigen::Vector3d direction = directions[k].cast<double>();
      if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {  // left the building through an opening
        hits[k].radiance = appearance.exterior(direction);
        hits[k].label = coco::kWindow;
        hits[k].depth = std::numeric_limits<float>::infinity();
        hits[k].valid = true;
        continue;
      }
      const TriangleTag& tag = tags[rh.hit.primID[k]];
      Eigen::Vector3d n(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]);
      n.normalize();
      if (n.dot(direction) > 0) n = -n;
      const double depth = rh.ray.tfar[k];
      const Eigen::Vector3d p = origin.cast<double>() + depth * direction;
      // A grazing view stretches the footprint along the surface.
      const double footprint = depth * pixel_angle[k] / std::max(0.2, -n.dot(direction));
      hits[k].radiance = appearance.radiance(p, n, tag, footprint);
      hits[k].label = coco::labelOf(tag.surface);
      hits[k].depth = static_cast<float>(depth);
      hits[k].wall_run = tag.wall_run;
      hits[k].valid = true;
    }
  }
};

SiteRenderer::SiteRenderer(const SiteModel& model, const std::vector<RigCamera>& cameras,
                           const AppearanceParams& appearance, std::uint64_t seed, const RenderOptions& options)
    : impl_(std::make_unique<Impl>(appearance, seed, model, options)) {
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
  cv::Mat labels(height, width, CV_8UC1, cv::Scalar(coco::kVoid));

  // Motion blur averages sub-exposures along the pose change (linear in translation, slerp in rotation).
  const int sub_samples = (T_world_cam_end && impl.params.motion_blur_exposure_s > 0)
                              ? subExposures(rays, T_world_cam, *T_world_cam_end)
                              : 1;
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

  const int thread_count = std::max(
      1, impl.options.threads > 0 ? impl.options.threads : static_cast<int>(std::thread::hardware_concurrency()));
  // Wall-run pixel counts per row of tiles, summed afterwards (integers: the order does not matter).
  const int tile_rows = (height + 3) / 4;
  const int tile_columns = (width + 3) / 4;
  std::vector<std::vector<int>> run_pixels(static_cast<std::size_t>(tile_rows));
  parallelFor(tile_rows, thread_count, [&](int tr) {
    std::vector<int>& counts = run_pixels[static_cast<std::size_t>(tr)];
    counts.assign(impl.wall_run_count, 0);
    int lanes[16];
    float pixel_angle[16];
    Eigen::Vector3f directions[16];
    Impl::Hit hits[16];
    for (int tc = 0; tc < tile_columns; ++tc) {
      bool any = false;
      for (int k = 0; k < 16; ++k) {
        const int u = tc * 4 + k % 4;
        const int v = tr * 4 + k / 4;
        const std::size_t i = static_cast<std::size_t>(v) * width + u;
        lanes[k] = (u < width && v < height && rays.vignette[i] > 0.0f) ? static_cast<int>(i) : -1;
        pixel_angle[k] = lanes[k] >= 0 ? rays.pixel_angle[i] : 0.0f;
        any = any || lanes[k] >= 0;
      }
      if (!any) continue;
      float sum[16] = {};
      for (int s = 0; s < sub_samples; ++s) {
        for (int k = 0; k < 16; ++k) {
          directions[k] =
              lanes[k] >= 0 ? Eigen::Vector3f(rotations[s] * rays.bearings[lanes[k]]) : Eigen::Vector3f::UnitZ();
        }
        impl.traceTile(origins[s], directions, lanes, pixel_angle, hits);
        for (int k = 0; k < 16; ++k) {
          if (!hits[k].valid) continue;
          sum[k] += hits[k].radiance;
          if (s > 0) continue;
          labels.data[lanes[k]] = hits[k].label;
          const float d = hits[k].depth;
          if (hits[k].wall_run >= 0 && d >= impl.options.visibility_min_depth_m &&
              d <= impl.options.visibility_max_depth_m) {
            ++counts[static_cast<std::size_t>(hits[k].wall_run)];
          }
        }
      }
      for (int k = 0; k < 16; ++k) {
        if (lanes[k] >= 0) radiance[lanes[k]] = rays.vignette[lanes[k]] * sum[k] / static_cast<float>(sub_samples);
      }
    }
  });

  // Auto exposure: the camera partly compensates the scene brightness (as the real one does), so dark
  // and bright areas stay different but neither saturates. Summed in pixel order (thread-count independent).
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
  const double read_variance = impl.params.noise_sigma * impl.params.noise_sigma;
  parallelFor(height, thread_count, [&](int v) {
    auto* row = view.image.ptr<std::uint8_t>(v);
    for (int u = 0; u < width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      if (rays.vignette[i] <= 0.0f) continue;
      const double level = gain * radiance[i];
      const double sigma = std::sqrt(read_variance + impl.params.shot_noise * level);
      const double noisy = level + sigma * gaussianFromHash(hash3(noise_seed, u, v, 7));
      row[u] = static_cast<std::uint8_t>(std::clamp(noisy + 0.5, 0.0, 255.0));
    }
  });
  if (impl.params.labels) {
    view.labels = labels;
    applyLabelNoise(impl.params.label_noise, noise_seed, thread_count, &view.labels);
  }
  view.wall_run_pixels.assign(impl.wall_run_count, 0);
  for (const auto& counts : run_pixels) {
    for (std::size_t r = 0; r < counts.size(); ++r) view.wall_run_pixels[r] += counts[r];
  }
  return view;
}

}  // namespace mvp::sim
