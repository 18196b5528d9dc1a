#include "frontend/place_recognition/keyframe_database.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace mvp {
namespace {

double l1Norm(const BowVector& bow) {
  double norm = 0.0;
  for (const auto& [word, weight] : bow) norm += std::abs(weight);
  return norm;
}

}  // namespace

void KeyFrameDatabase::add(KeyFrameId keyframe, BowVector bow) {
  erase(keyframe);
  const double norm = l1Norm(bow);
  if (norm > 0.0) {
    for (const auto& [word, weight] : bow) index_[word].push_back({keyframe, weight / norm});
  }
  entries_.emplace(keyframe, std::move(bow));
}

void KeyFrameDatabase::erase(KeyFrameId keyframe) {
  const auto entry = entries_.find(keyframe);
  if (entry == entries_.end()) return;
  for (const auto& [word, weight] : entry->second) {
    const auto postings = index_.find(word);
    if (postings == index_.end()) continue;  // a bow of norm 0 was not indexed
    std::erase_if(postings->second, [keyframe](const Posting& p) { return p.keyframe == keyframe; });
    if (postings->second.empty()) index_.erase(postings);
  }
  entries_.erase(entry);
}

const BowVector& KeyFrameDatabase::bow(KeyFrameId keyframe) const {
  const auto entry = entries_.find(keyframe);
  if (entry == entries_.end()) throw Error("keyframe database", "", "no keyframe " + std::to_string(keyframe));
  return entry->second;
}

std::vector<PlaceCandidate> KeyFrameDatabase::query(const BowVector& bow, double min_score, std::size_t max_results,
                                                    const std::function<bool(KeyFrameId)>& accept) const {
  std::vector<PlaceCandidate> candidates;
  const double norm = l1Norm(bow);
  if (norm == 0.0) return candidates;
  // With both vectors L1-normalized, 1 - 0.5 |a - b|_1 = 0.5 * sum over shared words of
  // (|a_w| + |b_w| - |a_w - b_w|): only the shared words count, which the index lists.
  std::map<KeyFrameId, double> shared;
  for (const auto& [word, weight] : bow) {
    const auto postings = index_.find(word);
    if (postings == index_.end()) continue;
    const double a = weight / norm;
    for (const Posting& p : postings->second) shared[p.keyframe] += std::abs(a) + std::abs(p.weight) - std::abs(a - p.weight);
  }
  for (const auto& [keyframe, sum] : shared) {
    const double score = std::clamp(0.5 * sum, 0.0, 1.0);
    if (score >= min_score && (!accept || accept(keyframe))) candidates.push_back({keyframe, score});
  }
  std::sort(candidates.begin(), candidates.end(), [](const PlaceCandidate& x, const PlaceCandidate& y) {
    return x.score != y.score ? x.score > y.score : x.keyframe < y.keyframe;
  });
  if (candidates.size() > max_results) candidates.resize(max_results);
  return candidates;
}

}  // namespace mvp
