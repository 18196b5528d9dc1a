#include "sim/label_noise.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "sim/parallel_for.hpp"
#include "sim/procedural_noise.hpp"
#include "sim/semantic_classes.hpp"

namespace mvp::sim {
namespace {

// Distance (pixels) of every pixel to the nearest pixel of `mask`.
cv::Mat distanceTo(const cv::Mat& mask) {
  cv::Mat distance;
  cv::distanceTransform(mask == 0, distance, cv::DIST_L2, 3);
  return distance;
}

// valueNoise2(seed, u / scale, v / scale) over an image, its lattice hashed once instead of per pixel.
class ImageValueNoise {
 public:
  ImageValueNoise(std::uint64_t seed, int width, int height, double scale)
      : scale_(scale), columns_(static_cast<int>(width / scale) + 2) {
    const int rows = static_cast<int>(height / scale) + 2;
    lattice_.resize(static_cast<std::size_t>(columns_) * rows);
    for (int y = 0; y < rows; ++y) {
      for (int x = 0; x < columns_; ++x) lattice_[static_cast<std::size_t>(y) * columns_ + x] = latticeValue(seed, x, y);
    }
  }

  double at(int u, int v) const {
    const double x = u / scale_;
    const double y = v / scale_;
    const double fx = std::floor(x);
    const double fy = std::floor(y);
    const double tx = x - fx;
    const double ty = y - fy;
    const double sx = tx * tx * (3 - 2 * tx);
    const double sy = ty * ty * (3 - 2 * ty);
    const double* l0 = &lattice_[static_cast<std::size_t>(fy) * columns_ + static_cast<std::size_t>(fx)];
    const double* l1 = l0 + columns_;
    const double a = l0[0] + (l0[1] - l0[0]) * sx;
    return a + ((l1[0] + (l1[1] - l1[0]) * sx) - a) * sy;
  }

 private:
  double scale_;
  int columns_;
  std::vector<double> lattice_;
};

std::uint8_t confusedLabel(std::uint8_t label) {
  switch (label) {
    case coco::kVoid: return coco::kVoid;
    case coco::kWall: return coco::kBuildingOther;
    default: return coco::kWall;
  }
}

}  // namespace

void applyLabelNoise(const LabelNoiseParams& params, std::uint64_t seed, int threads, cv::Mat* labels) {
  cv::Mat& out = *labels;
  const cv::Mat original = out.clone();
  if (params.boundary_bleed_px > 0) {
    const std::uint8_t classes[3] = {coco::kWall, coco::kFloor, coco::kCeiling};
    cv::Mat distances[3];
    parallelFor(3, std::min(threads, 3), [&](int c) { distances[c] = distanceTo(original == classes[c]); });
    const cv::Mat& to_wall = distances[0];
    const cv::Mat& to_floor = distances[1];
    const cv::Mat& to_ceiling = distances[2];
    const ImageValueNoise width_noise(seed + 41, out.cols, out.rows, 35.0);
    parallelFor(out.rows, threads, [&](int v) {
      const auto* source = original.ptr<std::uint8_t>(v);
      auto* row = out.ptr<std::uint8_t>(v);
      for (int u = 0; u < out.cols; ++u) {
        const std::uint8_t label = source[u];
        if (label != coco::kWall && label != coco::kFloor && label != coco::kCeiling) continue;
        // Signed band: > 0 the wall grows into floor/ceiling here, < 0 they grow into the wall.
        const double band = params.boundary_bleed_px * (2.0 * width_noise.at(u, v) - 1.0) * 1.6;
        if (label == coco::kWall && band < 0) {
          const float df = to_floor.at<float>(v, u);
          const float dc = to_ceiling.at<float>(v, u);
          if (std::min(df, dc) < -band) row[u] = df < dc ? coco::kFloor : coco::kCeiling;
        } else if (label != coco::kWall && band > 0 && to_wall.at<float>(v, u) < band) {
          row[u] = coco::kWall;
        }
      }
    });
  }
  if (params.confusion_rate > 0) {
    const double cell = params.blob_size_px;
    const ImageValueNoise wobble_noise(seed + 43, out.cols, out.rows, 12.0);
    parallelFor(out.rows, threads, [&](int v) {
      auto* row = out.ptr<std::uint8_t>(v);
      for (int u = 0; u < out.cols; ++u) {
        // Cells with wobbly borders, so confused regions look like blobs rather than squares.
        const double wobble = 0.6 * cell * (wobble_noise.at(u, v) - 0.5);
        const auto cu = static_cast<std::int64_t>(std::floor((u + wobble) / cell));
        const auto cv_ = static_cast<std::int64_t>(std::floor((v - wobble) / cell));
        if (unit(hash3(seed + 47, cu, cv_, 5)) < params.confusion_rate) row[u] = confusedLabel(row[u]);
      }
    });
  }
}

}  // namespace mvp::sim
