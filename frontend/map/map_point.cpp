#include "frontend/map/map_point.hpp"

#include <algorithm>
#include <cmath>

namespace mvp {

int MapPoint::predictLevel(double distance, const ScalePyramid& pyramid) const {
  if (!(distance > 0.0) || !(max_distance > 0.0)) return 0;
  const int level = static_cast<int>(std::ceil(std::log(max_distance / distance) / std::log(pyramid.scale_factor)));
  return std::clamp(level, 0, pyramid.levels - 1);
}

}  // namespace mvp
