// `mvp_slam vocabulary`: trains the place-recognition vocabulary on ORB features of dataset folders and
// image folders (docs/place_recognition.md). Dataset images go through what the SLAM does to them: the
// rig's masks and rotation (resolved as `run` resolves them, from the configuration's rig block) and the
// extractor configured from the SLAM module's `extractor` block, so the words are those the SLAM will see.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "core/camera/camera_factory.hpp"
#include "core/config/config.hpp"
#include "core/error.hpp"
#include "core/io/asl_dataset.hpp"
#include "core/io/project_file.hpp"
#include "core/pipeline/run_pipeline.hpp"
#include "frontend/features/orb_extractor.hpp"
#include "frontend/place_recognition/orb_vocabulary.hpp"
#include "tools/commands.hpp"

namespace fs = std::filesystem;

namespace mvp::tools {
namespace {

struct VocabularyArguments {
  std::vector<std::string> datasets;
  std::vector<std::string> image_dirs;
  std::string out;
  int every = 10;
  int images_every = 0;  // 0 = as --every
  VocabularyTrainParams train;
  std::string config = "configs/vio.yaml";
};

// What the SLAM takes from a pipeline file: its extractor, and the rig options `run` applies.
struct SlamSetup {
  OrbExtractorParams extractor;
  std::string calibration, imu, masks;
  bool rotate_180 = false;
};

SlamSetup readSlamSetup(const std::string& path) {
  const Config config = Config::load(path);
  const ConfigNode root = config.root();
  SlamSetup setup;
  const ConfigNode rig = root.child("rig", true);
  setup.calibration = rig.get<std::string>("calibration", "");
  setup.imu = rig.get<std::string>("imu", "");
  setup.masks = rig.get<std::string>("masks", "");
  setup.rotate_180 = rig.get<bool>("rotate_180", false);
  for (const ConfigNode& module : root.list("modules")) {
    if (module.get<std::string>("type") != "visual_inertial_slam") continue;
    const ConfigNode slam = module.child("params", true).child("slam", true);
    setup.extractor = OrbExtractorParams::fromConfig(slam.child("extractor", true));
    return setup;
  }
  throw Error(path, "", "no visual_inertial_slam module: its extractor configures the training");
}

std::string size(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

class Collector {
 public:
  explicit Collector(const SlamSetup& setup) : setup_(setup), extractor_(setup.extractor) {}

  // Every `every`-th frame of every camera, masked and rotated as the SLAM sees it.
  void addDataset(const std::string& dir, int every) {
    if (!fs::is_directory(dir)) throw Error(dir, "", "dataset folder not found");
    const AslDataset dataset = AslDataset::open(dir);
    Rig rig = resolveRig(dir, setup_.calibration, setup_.imu, setup_.masks);
    if (setup_.rotate_180) {
      for (RigCamera& camera : rig.cameras) rotateCamera180(&camera);
    }
    const std::size_t before = descriptors_.size(), descriptors_before = descriptor_count_;
    for (std::size_t c = 0; c < dataset.cameraCount() && c < rig.cameras.size(); ++c) {
      for (std::size_t i = 0; i < dataset.images(c).size(); i += static_cast<std::size_t>(every)) {
        cv::Mat image;
        try {
          image = dataset.loadImage(c, i);
        } catch (const Error& e) {
          spdlog::warn("skipping image: {}", e.what());  // as the run does
          continue;
        }
        const CameraModel& model = *rig.cameras[c].model;
        if (image.cols != model.width() || image.rows != model.height()) {
          throw Error(dataset.images(c)[i].path, "",
                      "the image is " + size(image.cols, image.rows) + ", the rig's " + rig.cameras[c].name + " " +
                          size(model.width(), model.height()));
        }
        if (rig.cameras[c].rotate_180) cv::rotate(image, image, cv::ROTATE_180);
        add(extractor_.extract(image, rig.cameras[c], static_cast<int>(c)).descriptors);
      }
    }
    if (descriptors_.size() == before) throw Error(dir, "", "the dataset has no images");
    spdlog::info("{}: {} images, {} descriptors", dir, descriptors_.size() - before,
                 descriptor_count_ - descriptors_before);
  }

  // Every `every`-th .png/.jpg of the folder by name, without a mask.
  void addImageFolder(const std::string& dir, int every) {
    if (!fs::is_directory(dir)) throw Error(dir, "", "image folder not found");
    std::vector<fs::path> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
      std::string extension = entry.path().extension().string();
      std::transform(extension.begin(), extension.end(), extension.begin(),
                     [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
      if (entry.is_regular_file() && (extension == ".png" || extension == ".jpg" || extension == ".jpeg")) {
        files.push_back(entry.path());
      }
    }
    if (files.empty()) throw Error(dir, "", "no .png or .jpg images in the folder");
    std::sort(files.begin(), files.end());
    const std::size_t before = descriptors_.size(), descriptors_before = descriptor_count_;
    for (std::size_t i = 0; i < files.size(); i += static_cast<std::size_t>(every)) {
      const cv::Mat image = cv::imread(files[i].string(), cv::IMREAD_GRAYSCALE);
      if (image.empty()) {
        spdlog::warn("skipping image: {}: cannot decode the image", files[i].string());
        continue;
      }
      add(extractor_.extract(image, plainCamera(image.size()), 0).descriptors);
    }
    if (descriptors_.size() == before) throw Error(dir, "", "no image of the folder could be decoded");
    spdlog::info("{}: {} images, {} descriptors", dir, descriptors_.size() - before,
                 descriptor_count_ - descriptors_before);
  }

  const std::vector<cv::Mat>& descriptors() const { return descriptors_; }
  std::size_t descriptorCount() const { return descriptor_count_; }

 private:
  void add(const cv::Mat& descriptors) {
    descriptors_.push_back(descriptors);
    descriptor_count_ += static_cast<std::size_t>(descriptors.rows);
  }

  // The extractor needs a camera only for the bearings, which training discards: an undistorted pinhole
  // of the image's size unprojects every pixel, so no keypoint is lost to the model.
  const RigCamera& plainCamera(const cv::Size& size) {
    auto [it, inserted] = plain_cameras_.try_emplace({size.width, size.height});
    if (inserted) {
      const double f = 0.5 * size.width;
      it->second.name = "image folder";
      it->second.model = makeCameraModel("pinhole", "none", {f, f, 0.5 * size.width, 0.5 * size.height}, {},
                                         size.width, size.height);
    }
    return it->second;
  }

  const SlamSetup& setup_;
  OrbExtractor extractor_;
  std::map<std::pair<int, int>, RigCamera> plain_cameras_;
  std::vector<cv::Mat> descriptors_;  // one matrix per image
  std::size_t descriptor_count_ = 0;
};

}  // namespace

Command addVocabularyCommand(CLI::App& app) {
  auto* command = app.add_subcommand("vocabulary", "train the place-recognition vocabulary on ORB features of images");
  auto arguments = std::make_shared<VocabularyArguments>();
  command->add_option("--dataset", arguments->datasets, "dataset folder (ASL layout); repeatable");
  command->add_option("--images", arguments->image_dirs, "folder of .png/.jpg images (no mask); repeatable");
  command->add_option("--out", arguments->out, "vocabulary file to write")->required();
  command->add_option("--every", arguments->every, "take every N-th frame of every camera (default 10)")
      ->check(CLI::Range(1, 1000000));
  command->add_option("--images-every", arguments->images_every,
                      "take every N-th image of the --images folders (default: as --every)")
      ->check(CLI::Range(1, 1000000));
  command->add_option("--branching", arguments->train.branching, "children per node (default 10)")->check(CLI::Range(2, 64));
  command->add_option("--levels", arguments->train.levels, "levels of the tree (default 4)")->check(CLI::Range(1, 8));
  command->add_option("--config", arguments->config,
                      "pipeline file whose visual_inertial_slam extractor and rig block are used (default configs/vio.yaml)");
  return {command, [arguments] {
            if (arguments->datasets.empty() && arguments->image_dirs.empty()) {
              throw Error("vocabulary", "", "give at least one --dataset or --images folder");
            }
            const SlamSetup setup = readSlamSetup(findProjectFile(arguments->config));
            Collector collector(setup);
            for (const std::string& dir : arguments->datasets) collector.addDataset(dir, arguments->every);
            const int images_every = arguments->images_every > 0 ? arguments->images_every : arguments->every;
            for (const std::string& dir : arguments->image_dirs) collector.addImageFolder(dir, images_every);
            spdlog::info("training on {} images, {} descriptors (branching {}, levels {})", collector.descriptors().size(),
                         collector.descriptorCount(), arguments->train.branching, arguments->train.levels);
            const auto started = std::chrono::steady_clock::now();
            const OrbVocabulary vocabulary = OrbVocabulary::train(collector.descriptors(), arguments->train);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            vocabulary.save(arguments->out);
            spdlog::info("wrote {}: {} words, {} bytes; trained in {:.1f} s", arguments->out, vocabulary.wordCount(),
                         fs::file_size(arguments->out), seconds);
            return 0;
          }};
}

}  // namespace mvp::tools
