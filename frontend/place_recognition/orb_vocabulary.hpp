#pragma once
// A bag-of-binary-words vocabulary for 256-bit ORB descriptors, for place recognition (loop closure,
// relocalization, map merging). It is written here because DBoW2 is not packaged in Debian; the file
// format is our own, so DBoW2/ORB-SLAM vocabularies are not read. The algorithms are the standard ones
// (Galvez-Lopez and Tardos 2012; Nister and Stewenius 2006): a tree of `levels` levels with `branching`
// children per node built by hierarchical k-majority clustering (greedy k-means++ seeding, Hamming
// distance, centre = per-bit majority), words at the leaves, tf-idf weights and the L1 score.
//
// File (docs/place_recognition.md): little endian; "MVPVOC", u32 version 1, u32 branching, u32 levels,
// u32 node count, then per node in breadth-first order u8 child count and 32 descriptor bytes (children of
// a node are consecutive, so the tree is rebuilt from the counts), then u32 word count and one f64 idf
// weight per word, words numbered by the order of their leaves.
#include <array>
#include <cstdint>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "frontend/features/descriptor_distance.hpp"

namespace mvp {

using WordId = std::uint32_t;
// Word -> tf-idf weight, L1-normalized (sum of |w| = 1); words of weight zero are left out.
using BowVector = std::map<WordId, double>;

struct VocabularyTrainParams {
  int branching = 10;          // children per node, in [2, 64]
  int levels = 4;              // depth of the tree, in [1, 8]
  int kmeans_iterations = 10;  // per node, in [1, 1000]; stops earlier when no assignment changes
  std::uint64_t seed = 1;
};

class OrbVocabulary {
 public:
  // `descriptors_per_image`: one CV_8UC1 N x 32 matrix per training image (empty matrices allowed). A node
  // holding no more distinct descriptors than `branching` gets one leaf per distinct descriptor. IDF weight
  // of a word = log(N_images / n_images_containing_word), over the images with descriptors (a word no
  // training image reaches counts as reached by one). Throws mvp::Error on no descriptors, a matrix of the
  // wrong type or width, or parameters out of range. Deterministic for a given input and seed.
  static OrbVocabulary train(const std::vector<cv::Mat>& descriptors_per_image, const VocabularyTrainParams& params);
  // Throws mvp::Error "<path>: <problem>" on a missing, truncated or malformed file, a wrong magic or version.
  static OrbVocabulary load(const std::string& path);
  // Atomic: a temporary file renamed over `path`.
  void save(const std::string& path) const;

  std::size_t wordCount() const { return weights_.size(); }
  int branching() const { return branching_; }
  int levels() const { return levels_; }
  // The idf of `word` (< wordCount()).
  double weight(WordId word) const { return weights_.at(word); }

  // The leaf reached by descending from the root to the closest child (Hamming; ties to the first).
  WordId word(const unsigned char* descriptor) const;
  // tf-idf: weight = idf * count / n_features, then L1-normalized. Empty for no descriptors.
  BowVector transform(const cv::Mat& descriptors) const;
  // 1 - 0.5 * |a/|a| - b/|b||_1, in [0, 1]: 1 for identical vectors, 0 for disjoint (or empty) ones.
  static double score(const BowVector& a, const BowVector& b);

 private:
  using Descriptor = std::array<unsigned char, kOrbDescriptorBytes>;
  struct Node {
    Descriptor descriptor{};        // the cluster centre (zeros at the root)
    std::uint32_t first_child = 0;
    std::uint32_t child_count = 0;  // 0 = a leaf
    WordId word = 0;                // leaves only
  };

  OrbVocabulary() = default;  // made by train() or load() only
  // Numbers the leaves in node order and sets first_child from the counts (breadth-first layout).
  void linkNodes();

  int branching_ = 0;
  int levels_ = 0;
  std::vector<Node> nodes_;      // breadth-first; nodes_[0] is the root
  std::vector<double> weights_;  // idf per word
};

}  // namespace mvp
