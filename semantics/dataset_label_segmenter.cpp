// `dataset_labels`: the label images of the dataset, cam<i>/labels/<stamp_ns>.png (8- or 16-bit, one value
// per pixel), as the simulator writes them. A frame without its label image has no labels.
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"
#include "core/registry.hpp"
#include "semantics/segmenter.hpp"

namespace mvp {
namespace {

class DatasetLabelSegmenter final : public Segmenter {
 public:
  void configure(const ConfigNode& node, const SegmenterContext& /*context*/) override {
    config_source_ = node.source();
    config_path_ = node.path();
  }

  void open(const std::string& dataset_dir) override {
    root_ = dataset_dir;
    if (root_.empty() || !std::filesystem::is_directory(root_)) {
      throw Error(config_source_, config_path_, "dataset_labels needs a dataset folder, got '" + root_ + "'");
    }
    // The ASL layout may be nested one level (dir/mav0).
    if (std::filesystem::is_directory(root_ + "/mav0")) root_ += "/mav0";
  }

  bool needsImages() const override { return false; }

  cv::Mat segment(std::size_t camera, std::int64_t stamp_ns, const cv::Mat& image) override {
    const std::string path = root_ + "/cam" + std::to_string(camera) + "/labels/" + std::to_string(stamp_ns) + ".png";
    if (!std::filesystem::exists(path)) return {};
    cv::Mat labels = cv::imread(path, cv::IMREAD_UNCHANGED);
    if (labels.empty() || labels.channels() != 1) throw Error(path, "", "not a one-channel label image");
    if (!image.empty() && labels.size() != image.size()) {
      throw Error(path, "", "label image is " + std::to_string(labels.cols) + "x" + std::to_string(labels.rows) +
                                ", its camera image " + std::to_string(image.cols) + "x" + std::to_string(image.rows));
    }
    labels.convertTo(labels, CV_16U);
    return labels;
  }

 private:
  std::string config_source_, config_path_;
  std::string root_;
};

}  // namespace

MVP_REGISTER(Segmenter, DatasetLabelSegmenter, "dataset_labels", "segmenter");

}  // namespace mvp
