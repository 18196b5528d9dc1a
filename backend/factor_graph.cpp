#include "backend/factor_graph.hpp"

#include "core/error.hpp"

namespace mvp {

FactorId FactorGraph::add(std::unique_ptr<Factor> factor) {
  if (!factor) throw Error("factor graph", "", "cannot add a null factor");
  if (factor->keys().empty()) throw Error("factor graph", "", factor->type() + " factor has no keys");
  const FactorId id = next_id_++;
  factors_.emplace(id, std::move(factor));
  return id;
}

void FactorGraph::remove(FactorId id) {
  if (factors_.erase(id) == 0) throw Error("factor graph", "", "no factor with id " + std::to_string(id));
}

const Factor& FactorGraph::factor(FactorId id) const {
  const auto it = factors_.find(id);
  if (it == factors_.end()) throw Error("factor graph", "", "no factor with id " + std::to_string(id));
  return *it->second;
}

Factor& FactorGraph::factor(FactorId id) {
  return const_cast<Factor&>(static_cast<const FactorGraph&>(*this).factor(id));
}

std::vector<FactorId> FactorGraph::ids() const {
  std::vector<FactorId> result;
  for (const auto& [id, f] : factors_) result.push_back(id);
  return result;
}

std::vector<FactorId> FactorGraph::factorsOn(Key key) const {
  std::vector<FactorId> result;
  for (const auto& [id, f] : factors_) {
    for (const Key& k : f->keys()) {
      if (k == key) {
        result.push_back(id);
        break;
      }
    }
  }
  return result;
}

std::vector<Key> FactorGraph::keys() const {
  std::set<Key> all;
  for (const auto& [id, f] : factors_) all.insert(f->keys().begin(), f->keys().end());
  return {all.begin(), all.end()};
}

}  // namespace mvp
