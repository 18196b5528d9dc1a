#pragma once
// The Hilti 2026 table of official initial poses (init_gt_poses.csv): one row per run,
// "Sequence Name,Floor Plan,timestamp,tx,ty,tz,qx,qy,qz,qw", cam0 in the plan frame at t ~ 10005 s.
#include <string>
#include <vector>

#include "core/io/tum.hpp"

namespace mvp {

struct HiltiInitPose {
  std::string sequence;
  std::string floor_plan;  // file name of the plan PNG, e.g. "floor_1.png"
  StampedPose pose;
};

std::vector<HiltiInitPose> readHiltiInitPoses(const std::string& path);
// The row of `sequence`; Error listing the known sequences when it is absent.
HiltiInitPose findHiltiInitPose(const std::string& path, const std::string& sequence);

}  // namespace mvp
