#include "frontend/initialization/relative_pose_refinement.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "core/geometry/so3.hpp"

namespace mvp {
namespace {

// Sampson error of the epipolar constraint f_a . (t x R f_b) = 0 on the sphere: the constraint divided by
// its gradient with respect to both bearings within their tangent planes, i.e. to first order the
// angle the two rays must move to meet. Unlike the angle from one ray's epipolar plane it stays well
// weighted near the epipole, which a 200-degree lens sees (R, t: pose of b in a).
Eigen::Matrix<double, 1, 1> epipolarResidual(const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                                             const Eigen::Vector3d& f_a, const Eigen::Vector3d& f_b) {
  const Eigen::Vector3d g = R * f_b;
  const Eigen::Vector3d grad_a = t.cross(g);    // d/d f_a
  const Eigen::Vector3d grad_g = f_a.cross(t);  // d/d g (rotating g is rotating f_b)
  const double e = f_a.dot(grad_a);
  const double tangential = (grad_a - grad_a.dot(f_a) * f_a).squaredNorm() + (grad_g - grad_g.dot(g) * g).squaredNorm();
  return Eigen::Matrix<double, 1, 1>(e / std::sqrt(std::max(tangential, 1e-24)));
}

// An orthonormal basis of the plane orthogonal to the unit vector u.
Eigen::Matrix<double, 3, 2> tangentBasis(const Eigen::Vector3d& u) {
  const Eigen::Vector3d helper = std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  Eigen::Matrix<double, 3, 2> basis;
  basis.col(0) = u.cross(helper).normalized();
  basis.col(1) = u.cross(basis.col(0));
  return basis;
}

struct State {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;  // unit

  State plus(const Eigen::Matrix<double, 5, 1>& delta) const {
    return {R * so3::exp(delta.head<3>()), (t + tangentBasis(t) * delta.tail<2>()).normalized()};
  }
};

double cost(const State& s, const std::vector<Eigen::Vector3d>& fa, const std::vector<Eigen::Vector3d>& fb,
            const std::vector<int>& inliers, double huber) {
  double total = 0.0;
  for (const int i : inliers) {
    const double r = epipolarResidual(s.R, s.t, fa[static_cast<std::size_t>(i)], fb[static_cast<std::size_t>(i)])[0];
    const double a = std::abs(r);
    total += a <= huber ? 0.5 * r * r : huber * (a - 0.5 * huber);
  }
  return total;
}

}  // namespace

SE3 refineRelativePose(const SE3& T_a_b, const std::vector<Eigen::Vector3d>& bearings_a,
                       const std::vector<Eigen::Vector3d>& bearings_b, const std::vector<int>& inliers, double huber_rad,
                       int iterations) {
  const double length = T_a_b.translation().norm();
  if (length <= 0.0 || inliers.size() < 5) return T_a_b;
  State state{T_a_b.rotation(), T_a_b.translation() / length};
  double current = cost(state, bearings_a, bearings_b, inliers, huber_rad);
  double lambda = 1e-6;
  constexpr double kStep = 1e-7;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    Eigen::Matrix<double, 5, 5> H = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> g = Eigen::Matrix<double, 5, 1>::Zero();
    for (const int i : inliers) {
      const Eigen::Vector3d& fa = bearings_a[static_cast<std::size_t>(i)];
      const Eigen::Vector3d& fb = bearings_b[static_cast<std::size_t>(i)];
      const double r = epipolarResidual(state.R, state.t, fa, fb)[0];
      Eigen::Matrix<double, 1, 5> J;
      for (int k = 0; k < 5; ++k) {
        Eigen::Matrix<double, 5, 1> d = Eigen::Matrix<double, 5, 1>::Zero();
        d[k] = kStep;
        const State p = state.plus(d), m = state.plus(-d);
        J.col(k) = (epipolarResidual(p.R, p.t, fa, fb) - epipolarResidual(m.R, m.t, fa, fb)) / (2 * kStep);
      }
      // Iteratively reweighted least squares for the Huber loss.
      const double w = std::abs(r) <= huber_rad ? 1.0 : huber_rad / std::abs(r);
      H += w * J.transpose() * J;
      g += w * J.transpose() * r;
    }
    bool improved = false;
    while (!improved && lambda < 1e6) {
      Eigen::Matrix<double, 5, 5> damped = H;
      damped.diagonal() *= 1.0 + lambda;
      const Eigen::Matrix<double, 5, 1> delta = damped.ldlt().solve(-g);
      const State candidate = state.plus(delta);
      const double c = cost(candidate, bearings_a, bearings_b, inliers, huber_rad);
      if (c < current) {
        state = candidate;
        improved = current - c > 1e-12 * current;
        current = c;
        lambda = std::max(1e-9, lambda * 0.1);
        if (!improved) return SE3(state.R, state.t * length);  // converged
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  return SE3(state.R, state.t * length);
}

}  // namespace mvp
