// `mvp_slam convert`: a ROS 2 bag (Hilti layout) to a dataset folder.
#include <spdlog/spdlog.h>

#include "core/io/ros2/bag_to_asl.hpp"
#include "tools/commands.hpp"

namespace mvp::tools {

Command addConvertCommand(CLI::App& app) {
  auto* command = app.add_subcommand("convert", "convert a ROS 2 bag (Hilti layout) to a dataset folder");
  auto options = std::make_shared<BagConversionOptions>();
  auto no_verify = std::make_shared<bool>(false);
  command->add_option("--bag", options->bag, "bag folder (metadata.yaml + .db3) or .db3 file")->required();
  command->add_option("--out", options->output, "dataset folder to write")->required();
  command->add_option("--calib", options->calibration,
                      "Kalibr imucam file; it, the IMU file and masks beside it are copied into calib/");
  command->add_option("--image-topics", options->image_topics, "CompressedImage topics, cam0 first");
  command->add_option("--imu-topic", options->imu_topic, "Imu topic");
  command->add_option("--init-poses", options->init_poses_csv, "Hilti init_gt_poses.csv: writes init_pose.tum");
  command->add_option("--sequence", options->sequence, "sequence name in that table (default: the bag's name)");
  command->add_option("--floorplans", options->floorplans_dir, "folder of the plan PNGs: copies the sequence's plan");
  command->add_flag("--no-verify", *no_verify, "do not decode images to detect corrupt payloads");
  return {command, [options, no_verify] {
            options->verify_images = !*no_verify;
            const BagConversionSummary summary = convertBagToAsl(*options);
            std::string images;
            for (std::size_t c = 0; c < summary.images_written.size(); ++c) {
              images += (c ? ", " : "") + std::string("cam") + std::to_string(c) + " " +
                        std::to_string(summary.images_written[c]);
            }
            spdlog::info("wrote {}: images {}, imu {}; skipped {} undecodable images, {} out-of-order stamps",
                         options->output, images, summary.imu_written, summary.images_skipped, summary.stamps_skipped);
            return 0;
          }};
}

}  // namespace mvp::tools
