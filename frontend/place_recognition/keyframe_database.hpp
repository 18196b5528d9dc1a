#pragma once
// The keyframes' bags of words with an inverted index (word -> keyframes holding it), so a query scores
// only the keyframes that share a word with it, by the vocabulary's L1 score.
#include <functional>
#include <map>
#include <unordered_map>
#include <vector>

#include "frontend/map/map_ids.hpp"
#include "frontend/place_recognition/orb_vocabulary.hpp"

namespace mvp {

struct PlaceCandidate {
  KeyFrameId keyframe = 0;
  double score = 0.0;
};

class KeyFrameDatabase {
 public:
  // Replaces an existing entry of that id.
  void add(KeyFrameId keyframe, BowVector bow);
  // Unknown id: no-op.
  void erase(KeyFrameId keyframe);
  bool contains(KeyFrameId keyframe) const { return entries_.contains(keyframe); }
  std::size_t size() const { return entries_.size(); }
  // Throws mvp::Error on an unknown id.
  const BowVector& bow(KeyFrameId keyframe) const;

  // Keyframes sharing at least one word with `bow`, for which accept(id) is true (an empty accept takes
  // all), with score >= min_score, best first (ties by id ascending), at most max_results. The scores
  // equal OrbVocabulary::score up to rounding.
  std::vector<PlaceCandidate> query(const BowVector& bow, double min_score, std::size_t max_results,
                                    const std::function<bool(KeyFrameId)>& accept) const;

 private:
  struct Posting {
    KeyFrameId keyframe;
    double weight;  // L1-normalized
  };

  std::map<KeyFrameId, BowVector> entries_;
  std::unordered_map<WordId, std::vector<Posting>> index_;
};

}  // namespace mvp
