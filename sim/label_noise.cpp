#include "sim/label_noise.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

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

std::uint8_t confusedLabel(std::uint8_t label) {
  switch (label) {
    case coco::kVoid: return coco::kVoid;
    case coco::kWall: return coco::kBuildingOther;
    default: return coco::kWall;
  }
}

}  // namespace

void applyLabelNoise(const LabelNoiseParams& params, std::uint64_t seed, cv::Mat* labels) {
  cv::Mat& out = *labels;
  const cv::Mat original = out.clone();
  if (params.boundary_bleed_px > 0) {
    const cv::Mat to_wall = distanceTo(original == coco::kWall);
    const cv::Mat to_floor = distanceTo(original == coco::kFloor);
    const cv::Mat to_ceiling = distanceTo(original == coco::kCeiling);
    for (int v = 0; v < out.rows; ++v) {
      const auto* source = original.ptr<std::uint8_t>(v);
      auto* row = out.ptr<std::uint8_t>(v);
      for (int u = 0; u < out.cols; ++u) {
        const std::uint8_t label = source[u];
        if (label != coco::kWall && label != coco::kFloor && label != coco::kCeiling) continue;
        // Signed band: > 0 the wall grows into floor/ceiling here, < 0 they grow into the wall.
        const double band = params.boundary_bleed_px * (2.0 * valueNoise2(seed + 41, u / 35.0, v / 35.0) - 1.0) * 1.6;
        if (label == coco::kWall && band < 0) {
          const float df = to_floor.at<float>(v, u);
          const float dc = to_ceiling.at<float>(v, u);
          if (std::min(df, dc) < -band) row[u] = df < dc ? coco::kFloor : coco::kCeiling;
        } else if (label != coco::kWall && band > 0 && to_wall.at<float>(v, u) < band) {
          row[u] = coco::kWall;
        }
      }
    }
  }
  if (params.confusion_rate > 0) {
    const double cell = params.blob_size_px;
    for (int v = 0; v < out.rows; ++v) {
      auto* row = out.ptr<std::uint8_t>(v);
      for (int u = 0; u < out.cols; ++u) {
        // Cells with wobbly borders, so confused regions look like blobs rather than squares.
        const double wobble = 0.6 * cell * (valueNoise2(seed + 43, u / 12.0, v / 12.0) - 0.5);
        const auto cu = static_cast<std::int64_t>(std::floor((u + wobble) / cell));
        const auto cv_ = static_cast<std::int64_t>(std::floor((v - wobble) / cell));
        if (unit(hash3(seed + 47, cu, cv_, 5)) < params.confusion_rate) row[u] = confusedLabel(row[u]);
      }
    }
  }
}

}  // namespace mvp::sim
