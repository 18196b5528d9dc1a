#include "sim/contact_sheet.hpp"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "core/io/asl_dataset.hpp"
#include "sim/semantic_classes.hpp"

namespace fs = std::filesystem;

namespace mvp::sim {
namespace {

cv::Vec3b colourOf(unsigned char label) {
  switch (label) {
    case coco::kWall: return {60, 60, 230};           // red (BGR)
    case coco::kFloor: return {60, 200, 60};          // green
    case coco::kCeiling: return {230, 120, 40};       // blue
    case coco::kBuildingOther: return {0, 220, 255};  // yellow: columns
    case coco::kCardboard: return {200, 60, 200};     // magenta: clutter
    case coco::kFence: return {255, 255, 0};          // cyan: props, scaffolds, pipes
    case coco::kLight: return {255, 255, 255};
    case coco::kWindow: return {255, 200, 255};       // pale pink: outside, through windows
    default: return {0, 0, 0};
  }
}

cv::Mat overlay(const cv::Mat& gray, const cv::Mat& labels) {
  cv::Mat colour;
  cv::cvtColor(gray, colour, cv::COLOR_GRAY2BGR);
  if (labels.empty()) return colour;
  for (int v = 0; v < colour.rows; ++v) {
    for (int u = 0; u < colour.cols; ++u) {
      const unsigned char l = labels.at<unsigned char>(v, u);
      if (l == coco::kVoid) continue;
      const cv::Vec3b c = colourOf(l);
      cv::Vec3b& p = colour.at<cv::Vec3b>(v, u);
      for (int k = 0; k < 3; ++k) p[k] = static_cast<unsigned char>(0.55 * p[k] + 0.45 * c[k]);
    }
  }
  return colour;
}

}  // namespace

void writeContactSheet(const std::string& dataset_dir, const std::string& png_path, int frames) {
  const AslDataset dataset = AslDataset::open(dataset_dir);
  const std::size_t count = dataset.images(0).size();
  std::vector<cv::Mat> rows;
  for (int f = 0; f < frames; ++f) {
    const std::size_t index = (count - 1) * static_cast<std::size_t>(f + 1) / static_cast<std::size_t>(frames + 1);
    std::vector<cv::Mat> tiles;
    for (std::size_t cam = 0; cam < dataset.cameraCount(); ++cam) {
      const cv::Mat gray = dataset.loadImage(cam, index);
      const fs::path image(dataset.images(cam)[index].path);
      const cv::Mat labels = cv::imread((image.parent_path().parent_path() / "labels" / image.filename()).string(),
                                        cv::IMREAD_UNCHANGED);
      cv::Mat colour;
      cv::cvtColor(gray, colour, cv::COLOR_GRAY2BGR);
      tiles.push_back(colour);
      tiles.push_back(overlay(gray, labels));
    }
    cv::Mat row;
    cv::hconcat(tiles, row);
    rows.push_back(row);
  }
  cv::Mat sheet;
  cv::vconcat(rows, sheet);
  if (sheet.cols > 2400) cv::resize(sheet, sheet, cv::Size(), 2400.0 / sheet.cols, 2400.0 / sheet.cols, cv::INTER_AREA);
  if (!cv::imwrite(png_path, sheet)) throw Error(png_path, "", "cannot write the contact sheet");
}

}  // namespace mvp::sim
