#include "semantics/segmenter.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "tests/support/shared_data.hpp"

namespace fs = std::filesystem;

namespace mvp {
namespace {

std::unique_ptr<Segmenter> make(const std::string& yaml, const SegmenterContext& context) {
  const Config config = Config::fromString(yaml, "walls.yaml");
  return makeSegmenter(config.root(), context);
}

TEST(DatasetLabelSegmenter, ReadsTheLabelImageOfEachFrame) {
  const std::string dir = test::scratchDir();
  fs::create_directories(dir + "/cam1/labels");
  cv::Mat labels(4, 6, CV_8U, cv::Scalar(199));       // wall-other-merged
  labels.rowRange(2, 4).setTo(cv::Scalar(190));        // floor-other-merged
  cv::imwrite(dir + "/cam1/labels/1000.png", labels);
  const auto segmenter = make("type: dataset_labels\n", {dir, ""});
  const cv::Mat image(4, 6, CV_8U, cv::Scalar(0));
  const cv::Mat out = segmenter->segment(1, 1000, image);
  ASSERT_EQ(out.type(), CV_16U);
  EXPECT_EQ(segmenter->classAt(out, 0, 0), SemanticClass::Wall);
  EXPECT_EQ(segmenter->classAt(out, 5, 3), SemanticClass::Floor);
  EXPECT_EQ(segmenter->classAt(out, 6, 0), SemanticClass::Unknown);  // outside the image
  EXPECT_TRUE(segmenter->segment(1, 2000, image).empty());            // no label image for that frame
  EXPECT_THROW(segmenter->segment(1, 1000, cv::Mat(8, 6, CV_8U)), Error);  // sizes differ
}

TEST(Segmenter, BadBlocksFailWithTheKey) {
  EXPECT_THROW(make("type: magic\n", {}), Error);
  EXPECT_THROW(make("type: dataset_labels\n", {"/no/such/dataset", ""}), Error);
  EXPECT_THROW(make("type: dataset_labels\nclasses: ade20k\n", {test::scratchDir(), ""}), Error);
  EXPECT_THROW(make("type: onnx\nmodel: missing.onnx\ninput_width: 8\ninput_height: 8\n", {"", test::scratchDir()}),
               Error);
}

// Two 1x1-convolution models on an 8x8 one-channel input, written with Debian's python3-onnx:
// scores.onnx maps intensity x in [0, 1] to 3 class scores (4 - 10x, 0, 10x - 6: dark 0, mid 1, bright 2),
// labels.onnx returns 255 x, i.e. the pixel value as the label.
const char* kWriteModels = R"(import sys
import onnx
from onnx import helper, TensorProto
def conv(path, weights, biases):
    c = len(weights)
    w = helper.make_tensor('W', TensorProto.FLOAT, [c, 1, 1, 1], weights)
    b = helper.make_tensor('B', TensorProto.FLOAT, [c], biases)
    node = helper.make_node('Conv', ['x', 'W', 'B'], ['y'], kernel_shape=[1, 1])
    graph = helper.make_graph([node], 'tiny', [helper.make_tensor_value_info('x', TensorProto.FLOAT, [1, 1, 8, 8])],
                              [helper.make_tensor_value_info('y', TensorProto.FLOAT, [1, c, 8, 8])], initializer=[w, b])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid('', 11)])
    model.ir_version = 6
    onnx.checker.check_model(model)
    onnx.save(model, path)
conv(sys.argv[1] + '/scores.onnx', [-10.0, 0.0, 10.0], [4.0, 0.0, -6.0])
conv(sys.argv[1] + '/labels.onnx', [255.0], [0.0])
)";

std::string writeTinyModels() {
  const std::string dir = test::scratchDir();
  std::ofstream(dir + "/write_models.py") << kWriteModels;
  const std::string command = "/usr/bin/python3 " + dir + "/write_models.py " + dir;
  if (std::system(command.c_str()) != 0) return "";
  return dir;
}

// 16 x 16: columns 0-5 black, 6-9 mid grey, 10-15 white; the model sees it at 8 x 8.
cv::Mat threeBands() {
  cv::Mat image(16, 16, CV_8U, cv::Scalar(0));
  image.colRange(6, 10).setTo(cv::Scalar(128));
  image.colRange(10, 16).setTo(cv::Scalar(255));
  return image;
}

TEST(OnnxSegmenter, ArgMaxOfTheModelsScoresThroughTheClassTable) {
  const std::string dir = writeTinyModels();
  ASSERT_FALSE(dir.empty()) << "python3-onnx is missing: scripts/install_deps.sh installs it";
  const auto segmenter = make(
      "type: onnx\nmodel: scores.onnx\ninput_width: 8\ninput_height: 8\nchannels: 1\n"
      "classes: {floor: [0], ceiling: [1], wall: [2]}\n",
      {"", dir});
  const cv::Mat labels = segmenter->segment(0, 0, threeBands());
  ASSERT_EQ(labels.size(), cv::Size(16, 16));
  EXPECT_EQ(segmenter->classAt(labels, 1, 3), SemanticClass::Floor);
  EXPECT_EQ(segmenter->classAt(labels, 7, 8), SemanticClass::Ceiling);
  EXPECT_EQ(segmenter->classAt(labels, 14, 15), SemanticClass::Wall);
}

TEST(OnnxSegmenter, LabelOutputAndThreeChannelInput) {
  const std::string dir = writeTinyModels();
  ASSERT_FALSE(dir.empty()) << "python3-onnx is missing: scripts/install_deps.sh installs it";
  const auto segmenter = make(
      "type: onnx\nmodel: labels.onnx\ninput_width: 8\ninput_height: 8\nchannels: 1\noutput: labels\n"
      "classes: {wall: [255], floor: [0]}\n",
      {"", dir});
  cv::Mat colour;
  cv::cvtColor(threeBands(), colour, cv::COLOR_GRAY2BGR);
  const cv::Mat labels = segmenter->segment(0, 0, colour);
  EXPECT_EQ(labels.at<std::uint16_t>(0, 0), 0);
  EXPECT_EQ(labels.at<std::uint16_t>(0, 7), 128);
  EXPECT_EQ(segmenter->classAt(labels, 15, 0), SemanticClass::Wall);
  EXPECT_EQ(segmenter->classAt(labels, 0, 0), SemanticClass::Floor);
  EXPECT_EQ(segmenter->classAt(labels, 7, 0), SemanticClass::Other);
}

TEST(OnnxSegmenter, ACorruptModelIsAClearError) {
  const std::string dir = test::scratchDir();
  std::ofstream(dir + "/broken.onnx") << "not a protobuf";
  try {
    make("type: onnx\nmodel: broken.onnx\ninput_width: 8\ninput_height: 8\n", {"", dir});
    FAIL() << "a corrupt model loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.onnx"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvp
