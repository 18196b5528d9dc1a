#include "sim/tour_generator.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <queue>
#include <random>

#include "core/error.hpp"
#include "core/geometry/pose4dof.hpp"

namespace mvp::sim {
namespace {

constexpr double kCell_m = 0.1;
constexpr double kRate_hz = 100.0;
constexpr double kWallCrossingCost = 40.0;   // a door through a thin wall costs like a 4 m detour
constexpr double kMaxCrossableWall_m = 0.35; // thicker walls (facade, cores) are never crossed

struct Grid {
  int cols = 0, rows = 0;
  Eigen::Vector2d lo;
  cv::Mat free_distance;   // m to the nearest wall, for free cells inside the building
  cv::Mat crossable;       // thin-wall cells a door may be cut through
  // Wall cells whose run of wall cells along x (along y) is no longer than a crossable wall: a walk
  // crosses a wall straight through its thickness, never lengthwise inside it.
  cv::Mat thin_along_x, thin_along_y;
  cv::Mat inside;          // free cells not connected to the raster border through gaps narrower than a window
  cv::Mat reachable;       // inside cells of the largest region a walk can cover (through crossable walls)

  Eigen::Vector2d centre(int c, int r) const { return lo + Eigen::Vector2d(c + 0.5, r + 0.5) * kCell_m; }
};

// Wall cells of `walls` (rows = runs along x) whose run of consecutive wall cells is at most `max_cells` long.
cv::Mat shortRuns(const cv::Mat& walls, int max_cells) {
  cv::Mat thin = cv::Mat::zeros(walls.size(), CV_8UC1);
  for (int r = 0; r < walls.rows; ++r) {
    int c = 0;
    while (c < walls.cols) {
      if (!walls.at<unsigned char>(r, c)) {
        ++c;
        continue;
      }
      int end = c;
      while (end < walls.cols && walls.at<unsigned char>(r, end)) ++end;
      if (end - c <= max_cells) thin(cv::Range(r, r + 1), cv::Range(c, end)).setTo(255);
      c = end;
    }
  }
  return thin;
}

Grid buildGrid(const FloorPlan& plan, double outline_gap_m) {
  Grid g;
  g.lo = plan.rasterMin();
  const Eigen::Vector2d extent = plan.rasterMax() - g.lo;
  g.cols = static_cast<int>(std::ceil(extent.x() / kCell_m));
  g.rows = static_cast<int>(std::ceil(extent.y() / kCell_m));
  cv::Mat walls;
  cv::resize(plan.walls, walls, cv::Size(g.cols, g.rows), 0, 0, cv::INTER_AREA);
  walls = walls > 0;
  cv::flip(walls, walls, 0);  // row index grows with y
  cv::distanceTransform(walls == 0, g.free_distance, cv::DIST_L2, 3);
  g.free_distance *= kCell_m;
  cv::Mat wall_depth;
  cv::distanceTransform(walls, wall_depth, cv::DIST_L2, 3);
  g.crossable = (wall_depth * kCell_m <= 0.5 * kMaxCrossableWall_m) & (walls > 0);
  const int max_cells = static_cast<int>(std::floor(kMaxCrossableWall_m / kCell_m));
  g.thin_along_x = shortRuns(walls, max_cells);
  g.thin_along_y = shortRuns(walls.t(), max_cells).t();
  // Outside: free space reached from beyond the raster past walls grown by half the outline gap (so gaps
  // narrower than it are shut, however thin the piers beside them), grown back by as much. The raster is
  // padded with free space first: walls near its edge must not seal the border.
  const int gap = static_cast<int>(std::lround(outline_gap_m / kCell_m)) | 1;
  const cv::Mat disk = cv::getStructuringElement(cv::MORPH_ELLIPSE, {gap, gap});
  cv::Mat grown;
  cv::copyMakeBorder(walls, grown, gap, gap, gap, gap, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::dilate(grown, grown, disk, {-1, -1}, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat outside = (grown == 0);
  cv::floodFill(outside, cv::Point(0, 0), cv::Scalar(128));  // the padding is one connected ring
  outside = (outside == 128);
  cv::dilate(outside, outside, disk, {-1, -1}, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  outside = outside(cv::Rect(gap, gap, g.cols, g.rows)).clone();
  g.inside = (walls == 0) & (outside == 0);  // free, and not reached from the border
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(g.inside | g.crossable, labels, stats, centroids, 4, CV_32S);
  int largest = 0;
  for (int l = 1; l < count; ++l) {
    if (!largest || stats.at<int>(l, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA)) largest = l;
  }
  g.reachable = (labels == largest) & g.inside;
  return g;
}

// Cheapest 8-connected path between two cells (Dijkstra with a clearance-aware cost).
std::vector<cv::Point> findPath(const Grid& g, cv::Point from, cv::Point to, double clearance) {
  const int n = g.cols * g.rows;
  std::vector<double> cost(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<int> parent(static_cast<std::size_t>(n), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const auto index = [&](cv::Point p) { return p.y * g.cols + p.x; };
  cost[static_cast<std::size_t>(index(from))] = 0;
  open.push({0, index(from)});
  while (!open.empty()) {
    const auto [c, i] = open.top();
    open.pop();
    if (c > cost[static_cast<std::size_t>(i)]) continue;
    if (i == index(to)) break;
    const cv::Point p(i % g.cols, i / g.cols);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const cv::Point q(p.x + dx, p.y + dy);
        if (q.x < 0 || q.y < 0 || q.x >= g.cols || q.y >= g.rows) continue;
        double step = std::hypot(dx, dy);
        const cv::Mat& thin = dx ? g.thin_along_x : g.thin_along_y;
        // Out of a wall the same way as in: across it, not out of its side near an end.
        if (g.crossable.at<unsigned char>(p) && ((dx && dy) || !thin.at<unsigned char>(p))) continue;
        if (g.crossable.at<unsigned char>(q)) {
          // Through a wall only straight (axis-aligned), across its thickness and at a price, so doors are
          // few and clean.
          if (dx && dy) continue;
          if (!thin.at<unsigned char>(q)) continue;
          step += kWallCrossingCost / 3.0;
        } else if (!g.inside.at<unsigned char>(q)) {
          continue;
        } else {
          const double d = g.free_distance.at<float>(q);
          if (d < clearance) step += 5.0 * (clearance - d) / kCell_m;  // hug the middle of corridors
          step += 0.3 / std::max(d, 0.1);
        }
        const double next = c + step;
        const int j = index(q);
        if (next < cost[static_cast<std::size_t>(j)]) {
          cost[static_cast<std::size_t>(j)] = next;
          parent[static_cast<std::size_t>(j)] = i;
          open.push({next, j});
        }
      }
    }
  }
  std::vector<cv::Point> path;
  if (parent[static_cast<std::size_t>(index(to))] < 0 && from != to) return path;
  for (int i = index(to); i >= 0; i = parent[static_cast<std::size_t>(i)]) path.emplace_back(i % g.cols, i / g.cols);
  std::reverse(path.begin(), path.end());
  return path;
}

// Moving average over +-`half` points, then resampled every `step` metres of arc length. The window
// shrinks to end at the nearest point inside a wall (`in_wall`), so a crossing stays where the raw path
// put it, straight through the wall, rather than being averaged into a slanted cut or a clipped corner.
std::vector<Eigen::Vector2d> smoothAndResample(const std::vector<Eigen::Vector2d>& raw, const std::vector<bool>& in_wall,
                                               int half, double step) {
  const long n = static_cast<long>(raw.size());
  std::vector<long> to_wall(raw.size());  // points to the nearest in-wall point, capped at `half`
  for (long i = 0, last = -n - half; i < n; ++i) {
    if (in_wall[static_cast<std::size_t>(i)]) last = i;
    to_wall[static_cast<std::size_t>(i)] = std::min<long>(half, i - last);
  }
  for (long i = n - 1, next = 2 * n + half; i >= 0; --i) {
    if (in_wall[static_cast<std::size_t>(i)]) next = i;
    to_wall[static_cast<std::size_t>(i)] = std::min(to_wall[static_cast<std::size_t>(i)], next - i);
  }
  std::vector<Eigen::Vector2d> smooth(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int count = 0;
    const long window = to_wall[i];
    for (long k = -window; k <= window; ++k) {
      const auto j = static_cast<long>(i) + k;
      if (j < 0 || j >= static_cast<long>(raw.size())) continue;
      sum += raw[static_cast<std::size_t>(j)];
      ++count;
    }
    smooth[i] = sum / count;
  }
  std::vector<Eigen::Vector2d> out{smooth.front()};
  double carried = 0;
  for (std::size_t i = 1; i < smooth.size(); ++i) {
    const Eigen::Vector2d d = smooth[i] - smooth[i - 1];
    double length = d.norm();
    double along = step - carried;
    while (along <= length) {
      out.push_back(smooth[i - 1] + d * (along / length));
      along += step;
    }
    carried = length - (along - step);
  }
  return out;
}

}  // namespace

Eigen::Matrix3d cam0Attitude(double yaw, double pitch) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d z(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
  const Eigen::Vector3d y = (up - up.dot(z) * z).normalized();
  Eigen::Matrix3d R;
  R.col(0) = y.cross(z);
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

std::vector<StampedPose> generateTour(const FloorPlan& plan, const TourParams& params, std::uint64_t seed, double t0,
                                      double duration_s, double floor_z) {
  if (!plan.hasRaster()) throw Error(plan.source, "", "a generated tour needs a plan raster");
  const Grid g = buildGrid(plan, params.outline_gap_m);
  std::mt19937_64 rng(seed * 0x2545f4914f6cdd1dULL + 3);
  std::uniform_int_distribution<int> col(0, g.cols - 1);
  std::uniform_int_distribution<int> row(0, g.rows - 1);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  std::vector<cv::Point> waypoints;
  for (int attempt = 0; attempt < 200000 && static_cast<int>(waypoints.size()) < params.waypoints; ++attempt) {
    const cv::Point p(col(rng), row(rng));
    if (!g.reachable.at<unsigned char>(p) || g.free_distance.at<float>(p) < params.clearance_m + 0.4) continue;
    if (!waypoints.empty() && cv::norm(p - waypoints.back()) * kCell_m < 4.0) continue;
    waypoints.push_back(p);
  }
  if (waypoints.size() < 2) throw Error(plan.source, "", "the plan has too little free space for a tour");
  if (params.return_to_start) waypoints.push_back(waypoints.front());

  std::vector<Eigen::Vector2d> raw;
  std::vector<bool> in_wall;  // the raw point is a wall cell: the path crosses a wall there
  // A waypoint the walk cannot reach from the previous one (a room closed by thick walls) is skipped:
  // joining the legs by a straight jump would walk through walls.
  cv::Point from = waypoints.front();
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const std::vector<cv::Point> leg = findPath(g, from, waypoints[i], params.clearance_m);
    if (leg.empty()) continue;
    for (const cv::Point& p : leg) {
      raw.push_back(g.centre(p.x, p.y));
      in_wall.push_back(g.crossable.at<unsigned char>(p) != 0);
    }
    from = waypoints[i];
  }
  if (raw.size() < 10) throw Error(plan.source, "", "no path between the tour's waypoints");
  const std::vector<Eigen::Vector2d> path = smoothAndResample(raw, in_wall, 6, 0.02);

  // The walk along the path: arc-length index, extra yaw (turns in place, reversals) and walking flag,
  // advanced in 10 ms steps with limited acceleration.
  const double dt = 1.0 / kRate_hz;
  const double step_m = 0.02;
  const double pitch = params.camera_pitch_deg * M_PI / 180.0;
  const double head = params.head_turn_deg * M_PI / 180.0;
  std::vector<StampedPose> poses;
  double s = 0;          // metres along the path
  double speed = 0;
  double direction = 1;  // +1 forward, -1 walking back (corridor reversal)
  double extra_yaw = 0;  // turned around: pi
  double t = 0;
  double next_turn = params.turn_in_place_every_s > 0 ? params.turn_in_place_every_s : 1e18;
  double turn_left = params.start_turn_deg * M_PI / 180.0;  // remaining in-place rotation, radians
  double reverse_until_s = -1;
  double next_reversal = 12.0 + 10.0 * uniform(rng);
  double gait_phase = 0;
  double yaw_state = std::numeric_limits<double>::quiet_NaN();
  const double s_end = step_m * static_cast<double>(path.size() - 1);
  const double head_phase = uniform(rng) * 6.28;
  while (t <= duration_s + 1.0) {
    const bool standing = t < params.standing_s;
    if (!standing && turn_left == 0 && t >= next_turn) {
      turn_left = 2 * M_PI * (uniform(rng) < 0.5 ? 1 : -1);
      next_turn += params.turn_in_place_every_s;
    }
    if (!standing && turn_left == 0 && t >= next_reversal && direction > 0 && s > 5.0) {
      turn_left = M_PI;                        // turn around, walk back a few metres, turn again
      direction = -1;
      reverse_until_s = s - 2.5 - 2.0 * uniform(rng);
      next_reversal = t + 20.0 + 15.0 * uniform(rng);
    }
    double target_speed = params.speed_mps;
    if (standing || turn_left != 0) target_speed = 0;
    if (s >= s_end - 0.5 && direction > 0) target_speed = 0;
    speed += std::clamp(target_speed - speed, -0.8 * dt, 0.8 * dt);  // 0.8 m/s^2
    if (turn_left != 0 && speed < 0.05) {
      const double rate = 0.9 * dt;  // rad/s in place
      const double d = std::copysign(std::min(std::abs(turn_left), rate), turn_left);
      extra_yaw += d;
      turn_left -= d;
    }
    s = std::clamp(s + direction * speed * dt, 0.0, s_end);
    if (direction < 0 && s <= reverse_until_s && turn_left == 0) {
      direction = 1;
      turn_left = -M_PI;
    }
    gait_phase += 2 * M_PI * 1.8 * dt * (speed / std::max(params.speed_mps, 0.1));
    const std::size_t i = std::min(path.size() - 2, static_cast<std::size_t>(s / step_m));
    const Eigen::Vector2d p = path[i] + (path[i + 1] - path[i]) * ((s - i * step_m) / step_m);
    const std::size_t a = i >= 25 ? i - 25 : 0;
    const std::size_t b = std::min(path.size() - 1, i + 25);
    const Eigen::Vector2d tangent = path[b] - path[a];
    const double path_yaw = std::atan2(tangent.y(), tangent.x());
    const double walking = std::min(1.0, speed / std::max(params.speed_mps, 0.1));
    double whip = 0;
    for (const FastTurn& turn : params.fast_turns) whip += turn.yawAt(t);
    const double wanted = path_yaw + extra_yaw + whip + walking * head * std::sin(2 * M_PI * t / 5.5 + head_phase);
    // The body yaw follows the wanted heading continuously (no 2 pi jumps).
    yaw_state = std::isnan(yaw_state) ? wanted : yaw_state + wrapAngle(wanted - yaw_state);
    const double bob = walking * 0.015 * std::sin(gait_phase);
    const Eigen::Vector2d sway = walking * 0.01 * std::sin(0.5 * gait_phase) * Eigen::Vector2d(-std::sin(path_yaw), std::cos(path_yaw));
    const Eigen::Vector3d position(p.x() + sway.x(), p.y() + sway.y(), floor_z + params.camera_height_m + bob);
    const double pitch_now = pitch + 0.04 * std::sin(2 * M_PI * t / 7.0);
    poses.push_back({t0 + t, SE3(cam0Attitude(yaw_state, pitch_now), position)});
    t += dt;
  }
  return poses;
}

}  // namespace mvp::sim
