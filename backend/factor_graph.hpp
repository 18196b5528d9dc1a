#pragma once
// The factors of one optimization and which variables are held fixed. Factors are owned here and
// addressed by the id add() returns; the variables themselves live in Values.
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "factors/factor.hpp"

namespace mvp {

using FactorId = std::size_t;

class FactorGraph {
 public:
  FactorId add(std::unique_ptr<Factor> factor);
  template <typename T, typename... Args>
  FactorId emplace(Args&&... args) {
    return add(std::make_unique<T>(std::forward<Args>(args)...));
  }
  // Throws mvp::Error for an unknown id.
  void remove(FactorId id);

  // A fixed variable keeps its value (its parameter block is constant in the problem).
  void fix(Key key) { fixed_.insert(key); }
  void free(Key key) { fixed_.erase(key); }
  bool isFixed(Key key) const { return fixed_.count(key) > 0; }
  const std::set<Key>& fixedKeys() const { return fixed_; }

  std::size_t size() const { return factors_.size(); }
  bool contains(FactorId id) const { return factors_.count(id) > 0; }
  const Factor& factor(FactorId id) const;
  Factor& factor(FactorId id);
  std::vector<FactorId> ids() const;
  // The factors that constrain `key`.
  std::vector<FactorId> factorsOn(Key key) const;
  // Every key some factor uses, sorted.
  std::vector<Key> keys() const;

  const std::map<FactorId, std::unique_ptr<Factor>>& factors() const { return factors_; }

 private:
  std::map<FactorId, std::unique_ptr<Factor>> factors_;
  std::set<Key> fixed_;
  FactorId next_id_ = 0;
};

}  // namespace mvp
