#include "semantics/wall_photo_consistency.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <limits>
#include <optional>

namespace mvp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The wall's horizontal frame: n_h . p = distance, `along` = (-n_y, n_x), the extent [begin, end] on it.
struct WallFrame {
  Eigen::Vector2d normal, along;
  double distance, begin, end;

  Eigen::Vector3d at(double a, double z) const {
    const Eigen::Vector2d p = normal * distance + along * a;
    return {p.x(), p.y(), z};
  }
};
WallFrame frameOf(const VerticalPlane& plane, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1) {
  const Eigen::Vector2d normal = plane.normal().head<2>().normalized();
  const Eigen::Vector2d along(-normal.y(), normal.x());
  const double a0 = along.dot(p0), a1 = along.dot(p1);
  return {normal, along, plane.distance, std::min(a0, a1), std::max(a0, a1)};
}
WallFrame frameOf(const FittedWall& wall) { return frameOf(wall.plane, wall.p0, wall.p1); }

float bilinear(const cv::Mat& image, const Eigen::Vector2d& uv) {
  const int x = static_cast<int>(uv.x()), y = static_cast<int>(uv.y());
  const float fx = static_cast<float>(uv.x() - x), fy = static_cast<float>(uv.y() - y);
  const float* r0 = image.ptr<float>(y);
  const float* r1 = image.ptr<float>(std::min(y + 1, image.rows - 1));
  const int x1 = std::min(x + 1, image.cols - 1);
  return (1 - fy) * ((1 - fx) * r0[x] + fx * r0[x1]) + fy * ((1 - fx) * r1[x] + fx * r1[x1]);
}

// Looks world points up in one view: in the camera that sees them most centrally, from the wall's front
// at an incidence below the limit.
class ViewSampler {
 public:
  ViewSampler(const PhotoView& view, const Eigen::Vector2d& wall_normal, const WallPhotoParams& params)
      : view_(view), normal_(wall_normal.x(), wall_normal.y(), 0.0),
        min_cos_incidence_(std::cos(params.max_incidence_deg * kPi / 180.0)) {
    for (const PhotoCamera& camera : view.cameras) {
      const SE3 T_world_cam = view.T_world_body * camera.T_body_cam;
      T_cam_world_.push_back(T_world_cam.inverse());
      centres_.push_back(T_world_cam.translation());
      min_cos_axis_.push_back(std::cos(camera.model->maxIncidenceAngle()));
    }
  }

  std::optional<float> operator()(const Eigen::Vector3d& x) const {
    int best = -1;
    double best_axis = -2.0;
    Eigen::Vector2d best_uv;
    for (std::size_t c = 0; c < view_.cameras.size(); ++c) {
      const PhotoCamera& camera = view_.cameras[c];
      if (camera.image.empty()) continue;
      const Eigen::Vector3d ray = x - centres_[c];
      const double range = ray.norm();
      if (!(range > 0.0) || -ray.dot(normal_) / range < min_cos_incidence_) continue;
      const Eigen::Vector3d p_cam = T_cam_world_[c] * x;
      const double axis = p_cam.z() / p_cam.norm();
      if (axis <= best_axis || axis < min_cos_axis_[c]) continue;
      Eigen::Vector2d uv;
      if (!camera.model->project(p_cam, &uv) || !(uv.x() >= 0.0 && uv.y() >= 0.0 && uv.x() <= camera.image.cols - 1.0 &&
                                                  uv.y() <= camera.image.rows - 1.0)) {
        continue;
      }
      if (!camera.valid_mask.empty() &&
          camera.valid_mask.at<std::uint8_t>(static_cast<int>(std::lround(uv.y())), static_cast<int>(std::lround(uv.x()))) == 0) {
        continue;
      }
      best = static_cast<int>(c);
      best_axis = axis;
      best_uv = uv;
    }
    if (best < 0) return std::nullopt;
    return bilinear(view_.cameras[static_cast<std::size_t>(best)].image, best_uv);
  }

 private:
  const PhotoView& view_;
  Eigen::Vector3d normal_;
  double min_cos_incidence_;
  std::vector<SE3> T_cam_world_;
  std::vector<Eigen::Vector3d> centres_;
  std::vector<double> min_cos_axis_;  // the models' field of view, as the cosine of the largest ray angle
};

enum class CellVerdict { None, Consistent, Inconsistent };

// Normalized cross-correlation of the samples both views have; nullopt without enough of them or texture.
std::optional<double> correlation(const std::vector<std::optional<float>>& a, const std::vector<std::optional<float>>& b,
                                  const WallPhotoParams& params) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i] || !b[i]) continue;
    const double x = *a[i], y = *b[i];
    sa += x, sb += y, saa += x * x, sbb += y * y, sab += x * y;
    ++n;
  }
  if (n < params.min_samples) return std::nullopt;
  const double va = saa / n - (sa / n) * (sa / n), vb = sbb / n - (sb / n) * (sb / n);
  const double min_variance = params.min_contrast * params.min_contrast;
  if (va < min_variance || vb < min_variance) return std::nullopt;
  return (sab / n - (sa / n) * (sb / n)) / std::sqrt(va * vb);
}

bool seesWall(const FittedWall& wall, const PhotoView& view, const WallPhotoParams& params,
              const WallOcclusionParams& occlusion) {
  const SightLineTally tally = tallySightLines(wall.plane, wall.p0, wall.p1, wall.z_min, wall.z_max, view.sight_lines, occlusion);
  return static_cast<int>(tally.ending.size()) >= params.min_visible_points;
}

}  // namespace

WallPhotoParams WallPhotoParams::fromConfig(const ConfigNode& node) {
  WallPhotoParams p;
  p.enabled = node.get<bool>("enabled", p.enabled);
  p.sample_step_m = node.getInRange<double>("sample_step_m", p.sample_step_m, 0.005, 1.0);
  p.bin_m = node.getInRange<double>("bin_m", p.bin_m, 0.05, 10.0);
  p.cell_height_m = node.getInRange<double>("cell_height_m", p.cell_height_m, 0.05, 10.0);
  p.smoothing_px = node.getInRange<double>("smoothing_px", p.smoothing_px, 0.0, 20.0);
  p.background_px = node.getInRange<double>("background_px", p.background_px, 0.0, 100.0);
  p.min_samples = node.getInRange<int>("min_samples", p.min_samples, 3, 100000);
  p.min_contrast = node.getInRange<double>("min_contrast", p.min_contrast, 0.0, 255.0);
  p.consistent_ncc = node.getInRange<double>("consistent_ncc", p.consistent_ncc, -1.0, 1.0);
  p.inconsistent_ncc = node.getInRange<double>("inconsistent_ncc", p.inconsistent_ncc, -1.0, p.consistent_ncc);
  p.max_incidence_deg = node.getInRange<double>("max_incidence_deg", p.max_incidence_deg, 0.0, 90.0);
  p.min_visible_points = node.getInRange<int>("min_visible_points", p.min_visible_points, 0, 100000);
  p.min_baseline_m = node.getInRange<double>("min_baseline_m", p.min_baseline_m, 0.0, 100.0);
  p.partners = node.getInRange<int>("partners", p.partners, 1, 100);
  p.window_keyframes = node.getInRange<int>("window_keyframes", p.window_keyframes, 1, 1000);
  p.min_cut_m = node.getInRange<double>("min_cut_m", p.min_cut_m, 0.0, 100.0);
  p.max_inconsistent_fraction = node.getInRange<double>("max_inconsistent_fraction", p.max_inconsistent_fraction, 0.0, 1.0);
  p.min_inconsistent_m = node.getInRange<double>("min_inconsistent_m", p.min_inconsistent_m, 0.0, 1000.0);
  p.tracked_votes = node.getInRange<int>("tracked_votes", p.tracked_votes, 0, 1000);
  p.cut_fits = node.get<bool>("cut_fits", p.cut_fits);
  return p;
}

cv::Mat photoImage(const cv::Mat& image, const WallPhotoParams& params) {
  cv::Mat grey = image;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  cv::Mat smoothed;
  grey.convertTo(smoothed, CV_32F, image.depth() == CV_16U ? 1.0 / 256.0 : 1.0);
  cv::Mat background;
  if (params.background_px > 0.0) {
    // The background is smooth: blurred at a quarter of the resolution and scaled back up it costs a
    // twentieth of the full-resolution blur (20 ms a camera, the photometric check's largest cost).
    cv::Mat small;
    cv::resize(smoothed, small, cv::Size(), 0.25, 0.25, cv::INTER_AREA);
    cv::GaussianBlur(small, small, cv::Size(0, 0), params.background_px / 4.0);
    cv::resize(small, background, smoothed.size(), 0.0, 0.0, cv::INTER_LINEAR);
  }
  if (params.smoothing_px > 0.0) cv::GaussianBlur(smoothed, smoothed, cv::Size(0, 0), params.smoothing_px);
  if (!background.empty()) smoothed -= background;
  return smoothed;
}

std::vector<const PhotoView*> photoPartners(const FittedWall& wall, const PhotoView& view,
                                            const std::vector<const PhotoView*>& recent, const WallPhotoParams& params,
                                            const WallOcclusionParams& occlusion) {
  std::vector<std::pair<double, const PhotoView*>> by_baseline;
  for (const PhotoView* other : recent) {
    if (other->keyframe == view.keyframe) continue;
    const double baseline = (other->T_world_body.translation() - view.T_world_body.translation()).norm();
    if (baseline < params.min_baseline_m || !seesWall(wall, *other, params, occlusion)) continue;
    by_baseline.emplace_back(baseline, other);
  }
  std::sort(by_baseline.begin(), by_baseline.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<const PhotoView*> partners;
  for (const auto& [baseline, other] : by_baseline) {
    if (static_cast<int>(partners.size()) >= params.partners) break;
    partners.push_back(other);
  }
  return partners;
}

std::string photoStretches(const FittedWall& wall, const PhotoView& view, const std::vector<const PhotoView*>& partners,
                           const WallPhotoParams& params, const WallOcclusionParams& occlusion) {
  if (partners.empty() || !seesWall(wall, view, params, occlusion)) return {};
  const WallFrame frame = frameOf(wall);
  const ViewSampler sample_view(view, frame.normal, params);
  std::vector<ViewSampler> sample_partners;
  for (const PhotoView* partner : partners) sample_partners.emplace_back(*partner, frame.normal, params);

  const std::size_t bins = static_cast<std::size_t>(std::ceil((frame.end - frame.begin) / params.bin_m - 1e-9));
  const int cells = std::max(1, static_cast<int>(std::ceil((wall.z_max - wall.z_min) / params.cell_height_m - 1e-9)));
  const double cell_height = (wall.z_max - wall.z_min) / cells;
  std::string stretches(bins, '.');
  std::vector<Eigen::Vector3d> grid;  // one cell's sample points, reused cell after cell
  std::vector<std::optional<float>> in_view, in_partner;
  for (std::size_t bin = 0; bin < bins; ++bin) {
    const double a0 = frame.begin + bin * params.bin_m, a1 = std::min(frame.end, a0 + params.bin_m);
    int consistent = 0, inconsistent = 0;
    for (int cell = 0; cell < cells; ++cell) {
      const double z0 = wall.z_min + cell * cell_height, z1 = z0 + cell_height;
      grid.clear();
      for (double a = a0 + 0.5 * params.sample_step_m; a < a1; a += params.sample_step_m) {
        for (double z = z0 + 0.5 * params.sample_step_m; z < z1; z += params.sample_step_m) grid.push_back(frame.at(a, z));
      }
      in_view.clear();
      for (const Eigen::Vector3d& x : grid) in_view.push_back(sample_view(x));
      bool agrees = false, undecided = false, disagrees = false;
      for (const ViewSampler& sample_partner : sample_partners) {
        in_partner.clear();
        for (const Eigen::Vector3d& x : grid) in_partner.push_back(sample_partner(x));
        const std::optional<double> ncc = correlation(in_view, in_partner, params);
        if (!ncc) continue;
        agrees |= *ncc >= params.consistent_ncc;
        disagrees |= *ncc < params.inconsistent_ncc;
        undecided |= *ncc >= params.inconsistent_ncc && *ncc < params.consistent_ncc;
      }
      // One partner that agrees is enough (the other may be occluded); disagreement must be unanimous.
      const CellVerdict verdict = agrees                      ? CellVerdict::Consistent
                                  : disagrees && !undecided ? CellVerdict::Inconsistent
                                                            : CellVerdict::None;
      consistent += verdict == CellVerdict::Consistent;
      inconsistent += verdict == CellVerdict::Inconsistent;
    }
    if (inconsistent > consistent) stretches[bin] = 'x';
    else if (consistent > 0) stretches[bin] = 'c';
  }
  return stretches;
}

SightLineTally photoVotes(const VerticalPlane& plane, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                          const std::string& stretches, const WallPhotoParams& params) {
  const WallFrame frame = frameOf(plane, p0, p1);
  SightLineTally votes;
  for (std::size_t bin = 0; bin < stretches.size(); ++bin) {
    if (stretches[bin] != 'x') continue;
    const double a = std::min(frame.end, frame.begin + (bin + 0.5) * params.bin_m);
    votes.through.insert(votes.through.end(), static_cast<std::size_t>(params.tracked_votes), frame.at(a, 0.0).head<2>());
  }
  return votes;
}

std::vector<FittedWall> cutAtInconsistentStretches(const FittedWall& wall, const std::string& stretches,
                                                   const std::vector<Eigen::Vector3d>& points, const WallFitParams& fit,
                                                   const WallPhotoParams& params) {
  const auto inconsistent = static_cast<double>(std::count(stretches.begin(), stretches.end(), 'x'));
  const auto evidence = inconsistent + static_cast<double>(std::count(stretches.begin(), stretches.end(), 'c'));
  if (evidence > 0 && inconsistent > params.max_inconsistent_fraction * evidence &&
      inconsistent * params.bin_m >= params.min_inconsistent_m) {
    return {};
  }
  const WallFrame frame = frameOf(wall);
  // Runs of 'x' (stretches without evidence inside a run do not end it) long enough to cut.
  std::vector<std::pair<double, double>> cuts;
  for (std::size_t i = 0; i < stretches.size();) {
    if (stretches[i] != 'x') {
      ++i;
      continue;
    }
    std::size_t last = i;
    for (std::size_t j = i; j < stretches.size() && stretches[j] != 'c'; ++j) {
      if (stretches[j] == 'x') last = j;
    }
    if ((last - i + 1) * params.bin_m >= params.min_cut_m) {
      cuts.emplace_back(frame.begin + i * params.bin_m, frame.begin + (last + 1) * params.bin_m);
    }
    i = last + 1;
  }
  if (cuts.empty()) return {wall};

  std::vector<std::pair<double, double>> pieces;
  double from = -std::numeric_limits<double>::infinity();
  for (const auto& [begin, end] : cuts) {
    pieces.emplace_back(from, begin);
    from = end;
  }
  pieces.emplace_back(from, std::numeric_limits<double>::infinity());
  std::vector<FittedWall> kept;
  for (const auto& [begin, end] : pieces) {
    FittedWall piece = wall;
    piece.inliers.clear();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, z_lo = lo, z_hi = -lo;
    for (const std::size_t i : wall.inliers) {
      const double a = frame.along.dot(points[i].head<2>());
      if (a < begin || a >= end) continue;
      piece.inliers.push_back(i);
      lo = std::min(lo, a), hi = std::max(hi, a);
      z_lo = std::min(z_lo, points[i].z()), z_hi = std::max(z_hi, points[i].z());
    }
    if (static_cast<int>(piece.inliers.size()) < fit.min_inliers || hi - lo < fit.min_length_m) continue;
    const Eigen::Vector3d p0 = frame.at(lo, 0.0), p1 = frame.at(hi, 0.0);
    piece.p0 = p0.head<2>();
    piece.p1 = p1.head<2>();
    piece.z_min = z_lo;
    piece.z_max = z_hi;
    kept.push_back(std::move(piece));
  }
  return kept;
}

}  // namespace mvp
