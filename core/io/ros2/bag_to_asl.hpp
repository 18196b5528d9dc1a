#pragma once
// `mvp_slam convert`: a ROS 2 bag (Hilti layout) to a dataset folder of the contract. Lossless and raw:
// every image payload is written byte for byte under its own format's extension (a JPEG stays the same
// JPEG; the dataset reader decodes whatever the CSV names), IMU rows at full precision, header stamps in
// ns with the +10000 s shift kept. No resizing, masking, rotation or time shift: those belong to the run.
#include <string>
#include <vector>

namespace mvp {

struct BagConversionOptions {
  std::string bag;
  std::string output;
  std::vector<std::string> image_topics = {"/cam0/image_raw/compressed", "/cam1/image_raw/compressed"};
  std::string imu_topic = "/imu/data_raw";
  std::string calibration;     // Kalibr imucam file; its folder's Kalibr IMU file and masks are copied too
  bool verify_images = true;   // decode each image once: a corrupt one is skipped and logged
  std::string init_poses_csv;  // Hilti init_gt_poses.csv: writes init_pose.tum for `sequence`
  std::string sequence;        // default: the bag folder's name
  std::string floorplans_dir;  // with init_poses_csv: copies the sequence's plan PNG as floorplan.png
};

struct BagConversionSummary {
  std::vector<std::size_t> images_written;  // per camera
  std::size_t imu_written = 0;
  std::size_t images_skipped = 0;    // undecodable payloads
  std::size_t stamps_skipped = 0;    // header stamps not after the previous one of their topic
};

BagConversionSummary convertBagToAsl(const BagConversionOptions& options);

}  // namespace mvp
