// The example plugin of docs/writing-a-factor.md: `example_point_distance`, the measured distance
// between two map points L(a) and L(b), residual (|p_a - p_b| - distance) / sigma. Autodiff, since it is
// not in a hot loop. It lives in tests/ and registers itself like any plugin in factors/.
#include <ceres/autodiff_cost_function.h>

#include "factors/factor.hpp"

namespace mvp {
namespace {

struct PointDistanceResidual {
  template <typename T>
  bool operator()(const T* a, const T* b, T* residual) const {
    using std::sqrt;
    const T dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    residual[0] = (sqrt(dx * dx + dy * dy + dz * dz) - T(distance)) / T(sigma);
    return true;
  }
  double distance;
  double sigma;
};

class ExamplePointDistanceFactor final : public Factor {
 public:
  std::string type() const override { return "example_point_distance"; }

  std::unique_ptr<ceres::CostFunction> costFunction() const override {
    return std::make_unique<ceres::AutoDiffCostFunction<PointDistanceResidual, 1, 3, 3>>(
        new PointDistanceResidual{distance_, sigma_});
  }

  void configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext&) override {
    setKeys(keys, 2);
    distance_ = params.get<double>("distance");
    sigma_ = params.get<double>("sigma", 0.01);
    const double values[2] = {distance_, sigma_};
    requireFinite(values, 2, "distance/sigma");
    if (!(sigma_ > 0.0)) params.fail("sigma", "must be positive");
  }

 private:
  double distance_ = 0.0;
  double sigma_ = 0.01;
};

}  // namespace

MVP_REGISTER_FACTOR(ExamplePointDistanceFactor, "example_point_distance");

}  // namespace mvp
