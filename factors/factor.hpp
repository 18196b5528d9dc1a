#pragma once
// A factor: the keys of the variables it constrains, a Ceres cost function over their storage (in key
// order) and a robust loss. Residuals are whitened inside the cost function. Plugins derive from Factor,
// read their measurement in configure() (so a graph can be written in YAML) and register with
// MVP_REGISTER_FACTOR. Only the backend builds the ceres::Problem.
#include <ceres/cost_function.h>
#include <ceres/loss_function.h>

#include <memory>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/registry.hpp"
#include "core/rig.hpp"
#include "core/variables/key.hpp"
#include "factors/robust_loss.hpp"

namespace mvp {

// What a factor read from YAML may need besides its own params (the rig for cameras and IMU noise).
struct FactorContext {
  const Rig* rig = nullptr;
};

class Factor {
 public:
  virtual ~Factor() = default;

  // The registered name ("reprojection", ...).
  virtual std::string type() const = 0;
  const std::vector<Key>& keys() const { return keys_; }

  // A new cost function whose parameter blocks are the keys' storages in key order (the caller owns it).
  virtual std::unique_ptr<ceres::CostFunction> costFunction() const = 0;
  // A new loss function, or null for plain least squares.
  std::unique_ptr<ceres::LossFunction> loss() const { return loss_.make(); }
  const RobustLoss& robustLoss() const { return loss_; }
  void setLoss(const RobustLoss& loss) { loss_ = loss; }

  // Reads the measurement and noise from `params` for the given keys; throws mvp::Error on a missing,
  // wrong or non-finite value.
  virtual void configure(const std::vector<Key>& keys, const ConfigNode& params, const FactorContext& context) = 0;

 protected:
  // Stores the keys after checking their count and that none repeats.
  void setKeys(std::vector<Key> keys, std::size_t expected_count);
  // Throws mvp::Error naming this factor when `value` has a NaN or infinite entry.
  void requireFinite(const double* values, int count, const std::string& what) const;

 private:
  std::vector<Key> keys_;
  RobustLoss loss_;
};

using FactorRegistry = Registry<Factor>;

// A factor from a YAML entry {type, keys: [X0, L3], params: {...}, loss: {type, scale}}.
std::unique_ptr<Factor> createFactor(const ConfigNode& entry, const FactorContext& context = {});

}  // namespace mvp

// At namespace scope at the end of the plugin's .cpp: MVP_REGISTER_FACTOR(ReprojectionFactor, "reprojection");
#define MVP_REGISTER_FACTOR(Type, name) MVP_REGISTER(::mvp::Factor, Type, name, "factor")
