// `onnx`: a semantic or panoptic segmentation model in ONNX, run through OpenCV DNN on each image. The
// image is resized to the model's input, scaled and mean-subtracted; the output is either per-class
// scores (1 x C x H x W, the label is the arg-max class index) or labels already (1 x 1 x H x W or 1 x H x W),
// resized back to the image with nearest-neighbour. Keys:
//   model: FILE.onnx   input_width, input_height   channels: 1|3   scale (1/255)   mean: [m] or [r, g, b]
//   output: scores|labels
#include <filesystem>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "core/registry.hpp"
#include "semantics/segmenter.hpp"

namespace mvp {
namespace {

class OnnxSegmenter final : public Segmenter {
 public:
  void configure(const ConfigNode& node, const SegmenterContext& context) override {
    std::filesystem::path model = node.get<std::string>("model");
    if (model.is_relative() && !context.config_dir.empty()) model = std::filesystem::path(context.config_dir) / model;
    if (!std::filesystem::exists(model)) node.fail("model", "no such file: " + model.string());
    try {
      net_ = cv::dnn::readNetFromONNX(model.string());
    } catch (const cv::Exception& e) {
      throw Error(model.string(), "", std::string("OpenCV DNN cannot load the model: ") + e.err);
    }
    if (net_.empty()) throw Error(model.string(), "", "OpenCV DNN loaded an empty network");
    model_path_ = model.string();
    size_ = cv::Size(node.getInRange<int>("input_width", 1, 8192), node.getInRange<int>("input_height", 1, 8192));
    channels_ = node.getInRange<int>("channels", 3, 1, 3);
    if (channels_ == 2) node.fail("channels", "must be 1 or 3");
    scale_ = node.getInRange<double>("scale", 1.0 / 255.0, 1e-9, 1e9);
    const std::vector<double> mean = node.get<std::vector<double>>("mean", {0.0});
    if (mean.size() != 1 && mean.size() != 3) node.fail("mean", "needs 1 or 3 values");
    mean_ = mean.size() == 1 ? cv::Scalar::all(mean[0]) : cv::Scalar(mean[0], mean[1], mean[2]);
    const std::string output = node.get<std::string>("output", "scores");
    if (output != "scores" && output != "labels") node.fail("output", "must be scores or labels, got '" + output + "'");
    output_is_scores_ = output == "scores";
  }

  cv::Mat segment(std::size_t /*camera*/, std::int64_t /*stamp_ns*/, const cv::Mat& image) override {
    cv::Mat input = image;
    if (channels_ == 3 && image.channels() == 1) cv::cvtColor(image, input, cv::COLOR_GRAY2BGR);
    if (channels_ == 1 && image.channels() == 3) cv::cvtColor(image, input, cv::COLOR_BGR2GRAY);
    net_.setInput(cv::dnn::blobFromImage(input, scale_, size_, mean_, false, false));
    const cv::Mat out = net_.forward();
    cv::Mat labels = output_is_scores_ ? argmaxOverClasses(out) : labelPlane(out);
    cv::resize(labels, labels, image.size(), 0, 0, cv::INTER_NEAREST);
    return labels;
  }

 private:
  // 1 x C x H x W scores -> H x W class indices.
  cv::Mat argmaxOverClasses(const cv::Mat& out) const {
    if (out.dims != 4 || out.size[0] != 1) throw Error(model_path_, "", "scores output is not 1 x C x H x W");
    const int classes = out.size[1], rows = out.size[2], cols = out.size[3];
    cv::Mat labels(rows, cols, CV_16U, cv::Scalar(0));
    const float* scores = out.ptr<float>();
    const std::size_t plane = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
    for (std::size_t p = 0; p < plane; ++p) {
      int best = 0;
      for (int c = 1; c < classes; ++c) {
        if (scores[static_cast<std::size_t>(c) * plane + p] > scores[static_cast<std::size_t>(best) * plane + p]) best = c;
      }
      labels.at<std::uint16_t>(static_cast<int>(p / static_cast<std::size_t>(cols)),
                               static_cast<int>(p % static_cast<std::size_t>(cols))) = static_cast<std::uint16_t>(best);
    }
    return labels;
  }

  // 1 x 1 x H x W or 1 x H x W labels -> H x W.
  cv::Mat labelPlane(const cv::Mat& out) const {
    const bool four = out.dims == 4 && out.size[0] == 1 && out.size[1] == 1;
    const bool three = out.dims == 3 && out.size[0] == 1;
    if (!four && !three) throw Error(model_path_, "", "labels output is not 1 x 1 x H x W or 1 x H x W");
    const int rows = out.size[out.dims - 2], cols = out.size[out.dims - 1];
    cv::Mat plane(rows, cols, out.type() & CV_MAT_DEPTH_MASK, const_cast<uchar*>(out.ptr()));
    cv::Mat labels;
    plane.convertTo(labels, CV_16U);
    return labels;
  }

  cv::dnn::Net net_;
  std::string model_path_;
  cv::Size size_;
  int channels_ = 3;
  double scale_ = 1.0 / 255.0;
  cv::Scalar mean_;
  bool output_is_scores_ = true;
};

}  // namespace

MVP_REGISTER(Segmenter, OnnxSegmenter, "onnx", "segmenter");

}  // namespace mvp
