#include "semantics/wall_occlusion.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace mvp {
namespace {

// The segment p0-p1 of `plane` as an interval along the plane's horizontal direction `along`.
struct Extent {
  Eigen::Vector2d along;
  double begin, end;
};
Extent extentOf(const VerticalPlane& plane, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1) {
  const Eigen::Vector3d n = plane.normal();
  const Eigen::Vector2d along(-n.y(), n.x());
  return {along, std::min(along.dot(p0), along.dot(p1)), std::max(along.dot(p0), along.dot(p1))};
}

}  // namespace

WallOcclusionParams WallOcclusionParams::fromConfig(const ConfigNode& node) {
  WallOcclusionParams p;
  p.enabled = node.get<bool>("enabled", p.enabled);
  p.behind_margin_m = node.getInRange<double>("behind_margin_m", p.behind_margin_m, 0.0, 100.0);
  p.end_margin_m = node.getInRange<double>("end_margin_m", p.end_margin_m, 0.0, 100.0);
  p.max_see_through_ratio = node.getInRange<double>("max_see_through_ratio", p.max_see_through_ratio, 0.0, 1000.0);
  p.min_see_through = node.getInRange<int>("min_see_through", p.min_see_through, 0, 1000000);
  p.across_keyframes = node.get<bool>("across_keyframes", p.across_keyframes);
  p.tally_window_keyframes = node.getInRange<int>("tally_window_keyframes", p.tally_window_keyframes, 0, 1000000);
  p.ending_band_m = node.getInRange<double>("ending_band_m", p.ending_band_m, 0.0, 100.0);
  p.min_through_tracked = node.getInRange<int>("min_through_tracked", p.min_through_tracked, 0, 1000000);
  p.bin_m = node.getInRange<double>("bin_m", p.bin_m, 0.01, 100.0);
  p.min_open_m = node.getInRange<double>("min_open_m", p.min_open_m, 0.0, 1000.0);
  p.max_open_fraction = node.getInRange<double>("max_open_fraction", p.max_open_fraction, 0.0, 1.0);
  p.max_through_fraction = node.getInRange<double>("max_through_fraction", p.max_through_fraction, 0.0, 1.0);
  p.min_through_gap = node.getInRange<int>("min_through_gap", p.min_through_gap, 1, 1000000);
  p.gap_window_keyframes = node.getInRange<int>("gap_window_keyframes", p.gap_window_keyframes, 1, 1000);
  p.split_at_doors = node.get<bool>("split_at_doors", p.split_at_doors);
  p.door_min_m = node.getInRange<double>("door_min_m", p.door_min_m, 0.0, 100.0);
  p.door_min_open = node.getInRange<int>("door_min_open", p.door_min_open, 1, 1000000);
  p.door_min_piece_m = node.getInRange<double>("door_min_piece_m", p.door_min_piece_m, 0.0, 1000.0);
  p.trim_open_ends = node.get<bool>("trim_open_ends", p.trim_open_ends);
  p.trim_min_m = node.getInRange<double>("trim_min_m", p.trim_min_m, 0.0, 100.0);
  p.trim_min_open = node.getInRange<int>("trim_min_open", p.trim_min_open, 0, 1000000);
  return p;
}

SightLineTally tallySightLines(const VerticalPlane& plane, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                               double z_min, double z_max, const std::vector<SightLine>& sight_lines,
                               const WallOcclusionParams& params) {
  const auto [along, e0, e1] = extentOf(plane, p0, p1);
  const double a0 = e0 + params.end_margin_m, a1 = e1 - params.end_margin_m;
  SightLineTally tally;
  for (const SightLine& s : sight_lines) {
    const double from = plane.signedDistance(s.camera_w);
    const double to = plane.signedDistance(s.point_w);
    if (std::abs(to) <= params.ending_band_m) {
      const double a = along.dot(s.point_w.head<2>());
      // Floor and ceiling points along the wall's foot and head are no evidence of it.
      if (a >= e0 && a <= e1 && s.point_w.z() >= z_min && s.point_w.z() <= z_max) tally.ending.push_back(s.point_w.head<2>());
      continue;
    }
    // The camera on one side, the point well past the plane on the other.
    if (from * to >= 0.0 || std::abs(to) < params.behind_margin_m) continue;
    const Eigen::Vector3d crossing = s.camera_w + (from / (from - to)) * (s.point_w - s.camera_w);
    const double a = along.dot(crossing.head<2>());
    if (a < a0 || a > a1 || crossing.z() < z_min || crossing.z() > z_max) continue;
    tally.through.push_back(crossing.head<2>());
  }
  return tally;
}

std::string stretchesOf(const VerticalPlane& plane, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                        const SightLineTally& tally, const WallOcclusionParams& params) {
  const auto [along, e0, e1] = extentOf(plane, p0, p1);
  const std::size_t bins = static_cast<std::size_t>(std::ceil((e1 - e0) / params.bin_m)) + 1;
  std::vector<int> through(bins, 0), ending(bins, 0);
  const auto bin = [&](const Eigen::Vector2d& p) -> std::optional<std::size_t> {
    const double a = along.dot(p);
    if (a < e0 || a > e1) return std::nullopt;  // the extent changed since (a re-fit, a merge)
    return static_cast<std::size_t>((a - e0) / params.bin_m);
  };
  for (const Eigen::Vector2d& p : tally.through) if (const auto b = bin(p)) ++through[*b];
  for (const Eigen::Vector2d& p : tally.ending) if (const auto b = bin(p)) ++ending[*b];
  std::string stretches(bins, '.');
  for (std::size_t b = 0; b < bins; ++b) {
    if (through[b] > ending[b]) stretches[b] = 'o';
    else if (ending[b] > 0) stretches[b] = 's';
  }
  if (along.dot(p0) > along.dot(p1)) std::reverse(stretches.begin(), stretches.end());
  return stretches;
}

std::optional<Doorway> doorwayIn(const std::string& stretches, double length_m, const WallOcclusionParams& params) {
  if (!params.enabled || !params.across_keyframes || !params.split_at_doors) return std::nullopt;
  const auto solid_within = [&](std::size_t begin, std::size_t end) {
    return std::find(stretches.begin() + static_cast<long>(begin), stretches.begin() + static_cast<long>(end), 's') !=
           stretches.begin() + static_cast<long>(end);
  };
  std::optional<Doorway> best;
  for (std::size_t begin = 0; begin < stretches.size();) {
    if (stretches[begin] == 's') { ++begin; continue; }
    std::size_t end = begin;
    while (end < stretches.size() && stretches[end] != 's') ++end;
    const auto open = std::count(stretches.begin() + static_cast<long>(begin), stretches.begin() + static_cast<long>(end), 'o');
    const double from = static_cast<double>(begin) * params.bin_m, to = static_cast<double>(end) * params.bin_m;
    if (open >= params.door_min_open && to - from >= params.door_min_m && from >= params.door_min_piece_m &&
        length_m - to >= params.door_min_piece_m && solid_within(0, begin) && solid_within(end, stretches.size()) &&
        (!best || to - from > best->to_m - best->from_m)) {
      best = Doorway{from, to, begin, end};
    }
    begin = end;
  }
  return best;
}

std::pair<double, double> openEnds(const std::string& stretches, double length_m, const WallOcclusionParams& params) {
  if (!params.enabled || !params.across_keyframes || !params.trim_open_ends) return {0.0, 0.0};
  // The run before the first solid stretch, from one end: its length (the last stretch may be short) and
  // its open stretches.
  const auto endRun = [&](auto begin, auto end) -> double {
    const auto solid = std::find(begin, end, 's');
    const auto open = std::count(begin, solid, 'o');
    const double run = std::min(length_m, static_cast<double>(solid - begin) * params.bin_m);
    return open >= params.trim_min_open && run >= params.trim_min_m ? run : 0.0;
  };
  const std::size_t bins = stretches.size();
  double at_p0 = endRun(stretches.begin(), stretches.end());
  // Counted from p1 the first stretch is the short remainder of length_m, not a whole bin_m.
  double at_p1 = endRun(stretches.rbegin(), stretches.rend());
  if (at_p1 > 0.0 && bins > 0) at_p1 = std::max(0.0, at_p1 - (static_cast<double>(bins) * params.bin_m - length_m));
  if (length_m - at_p0 - at_p1 < params.door_min_piece_m) {
    // Both would leave too little: the longer alone, if that leaves enough.
    if (at_p0 >= at_p1) at_p1 = 0.0; else at_p0 = 0.0;
    if (length_m - at_p0 - at_p1 < params.door_min_piece_m) return {0.0, 0.0};
  }
  return {at_p0, at_p1};
}

bool isSeenThroughOverKeyframes(const VerticalPlane& plane, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                                const SightLineTally& tally, const WallOcclusionParams& params) {
  return isSeenThroughOverKeyframes(tally, stretchesOf(plane, p0, p1, tally, params), params);
}

bool isSeenThroughOverKeyframes(const SightLineTally& tally, const std::string& stretches,
                                const WallOcclusionParams& params) {
  if (!params.enabled || !params.across_keyframes) return false;
  if (tally.through.size() < static_cast<std::size_t>(params.min_through_tracked)) return false;
  const double lines = static_cast<double>(tally.through.size() + tally.ending.size());
  if (static_cast<double>(tally.through.size()) > params.max_through_fraction * lines) return true;
  const auto open = static_cast<double>(std::count(stretches.begin(), stretches.end(), 'o'));
  const auto solid = static_cast<double>(std::count(stretches.begin(), stretches.end(), 's'));
  return open * params.bin_m >= params.min_open_m && open > params.max_open_fraction * (open + solid);
}

std::size_t linesThroughStretch(const VerticalPlane& plane, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                double z_min, double z_max, const std::vector<SightLine>& sight_lines,
                                const WallOcclusionParams& params) {
  return tallySightLines(plane, from, to, z_min, z_max, sight_lines, params).through.size();
}

std::size_t seeThroughCount(const FittedWall& wall, const std::vector<SightLine>& sight_lines,
                            const WallOcclusionParams& params) {
  return linesThroughStretch(wall.plane, wall.p0, wall.p1, wall.z_min, wall.z_max, sight_lines, params);
}

bool isSeenThrough(const FittedWall& wall, const std::vector<SightLine>& sight_lines, const WallOcclusionParams& params) {
  if (!params.enabled) return false;
  const double limit = std::max(static_cast<double>(params.min_see_through),
                                params.max_see_through_ratio * static_cast<double>(wall.inliers.size()));
  return static_cast<double>(seeThroughCount(wall, sight_lines, params)) >= limit;
}

}  // namespace mvp
