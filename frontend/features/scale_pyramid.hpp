#pragma once
// The image pyramid of the ORB extractor: level l is the image downscaled by scale_factor^l. Keypoint
// noise grows with the level, so measurement sigmas scale with scale(level).
#include <cmath>

namespace mvp {

struct ScalePyramid {
  double scale_factor = 1.2;
  int levels = 8;

  double scale(int level) const { return std::pow(scale_factor, level); }
  double sigma2(int level) const { return scale(level) * scale(level); }
};

}  // namespace mvp
