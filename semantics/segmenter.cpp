#include "semantics/segmenter.hpp"

#include "core/registry.hpp"

namespace mvp {

SemanticClass Segmenter::classAt(const cv::Mat& labels, int u, int v) const {
  if (labels.empty() || u < 0 || v < 0 || u >= labels.cols || v >= labels.rows) return SemanticClass::Unknown;
  return classes_.classOf(labels.at<std::uint16_t>(v, u));
}

std::unique_ptr<Segmenter> makeUnopenedSegmenter(const ConfigNode& node, const SegmenterContext& context) {
  const std::string type = node.get<std::string>("type");
  if (!Registry<Segmenter>::instance().contains(type)) {
    node.fail("type", "unknown segmenter '" + type + "'; known: dataset_labels, onnx");
  }
  std::unique_ptr<Segmenter> segmenter = Registry<Segmenter>::instance().create(type, "segmenter");
  if (node.has("classes")) {
    if (node.yaml()["classes"].IsScalar()) {
      const std::string name = node.get<std::string>("classes");
      if (name != "coco_panoptic") node.fail("classes", "unknown class table '" + name + "'; known: coco_panoptic");
    } else {
      segmenter->setClasses(ClassTable::fromConfig(node.child("classes")));
    }
  }
  segmenter->configure(node, context);
  return segmenter;
}

std::unique_ptr<Segmenter> makeSegmenter(const ConfigNode& node, const SegmenterContext& context) {
  std::unique_ptr<Segmenter> segmenter = makeUnopenedSegmenter(node, context);
  segmenter->open(context.dataset_dir);
  return segmenter;
}

}  // namespace mvp
