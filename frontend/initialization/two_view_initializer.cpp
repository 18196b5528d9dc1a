#include "frontend/initialization/two_view_initializer.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <opengv/relative_pose/CentralRelativeAdapter.hpp>
#include <opengv/sac/Ransac.hpp>
#include <opengv/sac_problems/relative_pose/CentralRelativePoseSacProblem.hpp>
#include <opengv/sac_problems/relative_pose/TranslationOnlySacProblem.hpp>

#include "core/error.hpp"
#include "core/median.hpp"
#include "frontend/geometry/bearing_triangulation.hpp"
#include "frontend/initialization/relative_pose_refinement.hpp"

namespace mvp {
namespace {

using SacProblem = opengv::sac_problems::relative_pose::CentralRelativePoseSacProblem;
using KnownRotationSacProblem = opengv::sac_problems::relative_pose::TranslationOnlySacProblem;
using AnySacProblem = opengv::sac::SampleConsensusProblem<opengv::transformation_t>;
constexpr double kDeg = std::numbers::pi / 180.0;

SacProblem::Algorithm algorithm(TwoViewInitializerParams::Solver solver) {
  switch (solver) {
    case TwoViewInitializerParams::Solver::kStewenius: return SacProblem::STEWENIUS;
    case TwoViewInitializerParams::Solver::kNister: return SacProblem::NISTER;
    case TwoViewInitializerParams::Solver::kSevenPoint: return SacProblem::SEVENPT;
    case TwoViewInitializerParams::Solver::kEightPoint: return SacProblem::EIGHTPT;
  }
  return SacProblem::STEWENIUS;
}

TwoViewResult failed(TwoViewResult result, std::string reason) {
  result.success = false;
  result.failure = std::move(reason);
  return result;
}

}  // namespace

TwoViewInitializerParams TwoViewInitializerParams::fromConfig(const ConfigNode& node) {
  TwoViewInitializerParams p;
  const std::string solver = node.get<std::string>("solver", "stewenius");
  if (solver == "stewenius") {
    p.solver = Solver::kStewenius;
  } else if (solver == "nister") {
    p.solver = Solver::kNister;
  } else if (solver == "seven_point") {
    p.solver = Solver::kSevenPoint;
  } else if (solver == "eight_point") {
    p.solver = Solver::kEightPoint;
  } else {
    node.fail("solver", "expected stewenius, nister, seven_point or eight_point, got '" + solver + "'");
  }
  p.inlier_angle_deg = node.getInRange<double>("inlier_angle_deg", p.inlier_angle_deg, 0.001, 10.0);
  p.max_iterations = node.getInRange<int>("max_iterations", p.max_iterations, 1, 1000000);
  p.min_parallax_deg = node.getInRange<double>("min_parallax_deg", p.min_parallax_deg, 0.0, 45.0);
  p.min_triangulated = node.getInRange<int>("min_triangulated", p.min_triangulated, 5, 100000);
  p.min_inlier_ratio = node.getInRange<double>("min_inlier_ratio", p.min_inlier_ratio, 0.0, 1.0);
  return p;
}

namespace {

// RANSAC on the full relative pose, or on the translation alone when R_a_b is known (the gyro's), then
// the same refinement, triangulation and acceptance checks.
TwoViewResult solveTwoView(const std::vector<Eigen::Vector3d>& bearings_a, const std::vector<Eigen::Vector3d>& bearings_b,
                           const std::optional<Eigen::Matrix3d>& R_a_b, const TwoViewInitializerParams& params) {
  if (bearings_a.size() != bearings_b.size()) {
    throw Error("two-view initialization", "", "the two bearing lists differ in length");
  }
  const std::size_t n = bearings_a.size();
  TwoViewResult result;
  result.inliers.assign(n, false);
  result.triangulated.assign(n, false);
  result.points.assign(n, Eigen::Vector3d::Zero());
  if (n < static_cast<std::size_t>(std::max(8, params.min_triangulated))) {
    return failed(result, "too few correspondences (" + std::to_string(n) + ")");
  }

  opengv::bearingVectors_t a(bearings_a.begin(), bearings_a.end());
  opengv::bearingVectors_t b(bearings_b.begin(), bearings_b.end());
  opengv::relative_pose::CentralRelativeAdapter adapter(a, b, R_a_b.value_or(Eigen::Matrix3d::Identity()));
  // OpenGV's distance is 1 - cos of the ray error.
  const double threshold = 1.0 - std::cos(params.inlier_angle_deg * kDeg);
  opengv::sac::Ransac<AnySacProblem> ransac;
  if (R_a_b) {
    ransac.sac_model_ = std::make_shared<KnownRotationSacProblem>(adapter, /*randomSeed=*/false);
  } else {
    ransac.sac_model_ = std::make_shared<SacProblem>(adapter, algorithm(params.solver), /*randomSeed=*/false);
  }
  ransac.threshold_ = threshold;
  ransac.max_iterations_ = params.max_iterations;
  if (!ransac.computeModel() || ransac.inliers_.size() < 8) return failed(result, "RANSAC found no relative pose");

  const opengv::transformation_t& model = ransac.model_coefficients_;
  const Eigen::Vector3d t = model.col(3);
  if (t.norm() < 1e-9) return failed(result, "no translation between the views");
  // Geometric refinement on the RANSAC inliers, the inliers again under the refined pose, and once more
  // (the RANSAC model's inlier set still holds outliers that a better pose excludes).
  result.T_a_b = SE3(Eigen::Matrix3d(model.block<3, 3>(0, 0)), t.normalized());
  std::vector<int> inliers = ransac.inliers_;
  for (int pass = 0; pass < 2; ++pass) {
    result.T_a_b = refineRelativePose(result.T_a_b, bearings_a, bearings_b, inliers, params.inlier_angle_deg * kDeg);
    opengv::transformation_t refined;
    refined.block<3, 3>(0, 0) = result.T_a_b.rotation();
    refined.col(3) = result.T_a_b.translation();
    ransac.sac_model_->selectWithinDistance(refined, threshold, inliers);
  }
  result.inlier_count = inliers.size();
  for (const int i : inliers) result.inliers[static_cast<std::size_t>(i)] = true;

  const TriangulationChecks checks{params.min_parallax_deg * kDeg, 2.0 * params.inlier_angle_deg * kDeg};
  std::vector<double> parallaxes;
  for (const int i : inliers) {
    const auto point = triangulateBearings(bearings_a[static_cast<std::size_t>(i)], bearings_b[static_cast<std::size_t>(i)],
                                           result.T_a_b, checks);
    if (!point) continue;
    result.triangulated[static_cast<std::size_t>(i)] = true;
    result.points[static_cast<std::size_t>(i)] = point->p_a;
    parallaxes.push_back(point->parallax_rad);
  }
  result.triangulated_count = parallaxes.size();
  if (!parallaxes.empty()) {
    result.median_parallax_deg = upperMedian(std::move(parallaxes)) / kDeg;
  }
  if (static_cast<double>(result.inlier_count) < params.min_inlier_ratio * static_cast<double>(n)) {
    return failed(result, "too few inliers (" + std::to_string(result.inlier_count) + " of " + std::to_string(n) + ")");
  }
  if (result.triangulated_count < static_cast<std::size_t>(params.min_triangulated)) {
    return failed(result, "too few points with parallax (" + std::to_string(result.triangulated_count) + ")");
  }
  result.success = true;
  return result;
}

}  // namespace

TwoViewResult initializeTwoView(const std::vector<Eigen::Vector3d>& bearings_a,
                                const std::vector<Eigen::Vector3d>& bearings_b, const TwoViewInitializerParams& params) {
  return solveTwoView(bearings_a, bearings_b, std::nullopt, params);
}

TwoViewResult initializeTwoViewWithRotation(const std::vector<Eigen::Vector3d>& bearings_a,
                                            const std::vector<Eigen::Vector3d>& bearings_b, const Eigen::Matrix3d& R_a_b,
                                            const TwoViewInitializerParams& params) {
  return solveTwoView(bearings_a, bearings_b, R_a_b, params);
}

}  // namespace mvp
