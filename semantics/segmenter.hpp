#pragma once
// Per-pixel semantic labels of a camera image, in the vocabulary of the segmenter's class table. Two
// sources are registered: `dataset_labels` (the label images a dataset carries, e.g. the simulator's) and
// `onnx` (a semantic/panoptic model run through OpenCV DNN). A YAML block selects and configures one:
//   segmenter: {type: dataset_labels | onnx, classes: coco_panoptic | {wall: [...], ...}, ...}
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "core/config/config.hpp"
#include "semantics/semantic_class.hpp"

namespace mvp {

struct SegmenterContext {
  std::string dataset_dir;  // the dataset being run (label images live in it)
  std::string config_dir;   // relative model paths resolve against the configuration file's folder
};

class Segmenter {
 public:
  virtual ~Segmenter() = default;
  // The source's own keys of the YAML block (everything but `type` and `classes`), read when the
  // pipeline is configured, before any dataset is known.
  virtual void configure(const ConfigNode& node, const SegmenterContext& context) = 0;
  // Binds the source to the dataset being run, before the first segment(); Error when it cannot serve it.
  virtual void open(const std::string& /*dataset_dir*/) {}
  // Whether segment() looks at the image's pixels (a model) or only at its camera and stamp (files).
  virtual bool needsImages() const { return true; }
  // Labels of `image` (camera index, stamp): CV_16UC1 of the image's size, or empty when this frame has none.
  virtual cv::Mat segment(std::size_t camera, std::int64_t stamp_ns, const cv::Mat& image) = 0;

  SemanticClass classAt(const cv::Mat& labels, int u, int v) const;
  const ClassTable& classes() const { return classes_; }
  void setClasses(ClassTable classes) { classes_ = std::move(classes); }

 private:
  ClassTable classes_ = ClassTable::cocoPanoptic();
};

// The segmenter of a `segmenter:` block, configured and opened on `context.dataset_dir`; Error naming the
// key for an unknown type or bad parameters.
std::unique_ptr<Segmenter> makeSegmenter(const ConfigNode& node, const SegmenterContext& context);
// Configured only (context.dataset_dir unused): a pipeline module opens it once its run's dataset exists.
std::unique_ptr<Segmenter> makeUnopenedSegmenter(const ConfigNode& node, const SegmenterContext& context);

}  // namespace mvp
