#include "frontend/place_recognition/orb_vocabulary.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <deque>
#include <fstream>
#include <iterator>
#include <random>
#include <set>

#include "core/error.hpp"
#include "core/io/json_file.hpp"

namespace mvp {
namespace {

constexpr char kMagic[] = {'M', 'V', 'P', 'V', 'O', 'C'};
constexpr std::uint32_t kVersion = 1;
constexpr int kMaxBranching = 64;
constexpr int kMaxLevels = 8;
constexpr int kDescriptorBits = 8 * kOrbDescriptorBytes;

using Descriptor = std::array<unsigned char, kOrbDescriptorBytes>;

void checkDescriptorMatrix(const cv::Mat& descriptors, const std::string& source) {
  if (descriptors.empty()) return;
  if (descriptors.type() != CV_8UC1 || descriptors.cols != kOrbDescriptorBytes) {
    throw Error(source, "", "descriptors must be a CV_8UC1 matrix of 32 columns");
  }
}

// A draw in [0, n) from the raw generator: the std distributions are implementation-defined, and the
// vocabulary must come out the same with every standard library.
std::uint64_t uniformBelow(std::mt19937_64& rng, std::uint64_t n) { return rng() % n; }

struct Clusters {
  std::vector<Descriptor> centres;
  std::vector<std::vector<std::uint32_t>> members;  // per centre, indices into the training descriptors
};

// k-majority: greedy k-means++ seeding (the first centre uniform; each next one the best, by the summed
// squared distance to the closest centre, of a few candidates drawn with probability proportional to that
// squared distance, as scikit-learn seeds k-means), then alternating per-bit majority centres and
// nearest-centre assignment. Fewer than k centres when the members hold fewer distinct descriptors;
// empty clusters are dropped.
Clusters kMajority(const std::vector<Descriptor>& all, const std::vector<std::uint32_t>& members, int k,
                   int iterations, std::mt19937_64& rng) {
  const std::size_t n = members.size();
  const auto distance = [&](std::size_t i, const Descriptor& centre) {
    return descriptorDistance(all[members[i]].data(), centre.data());
  };
  const auto squaredDistances = [&](const Descriptor& centre, const std::vector<std::uint64_t>& bound) {
    std::vector<std::uint64_t> d2(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t d = distance(i, centre);
      d2[i] = bound.empty() ? d * d : std::min(bound[i], d * d);
    }
    return d2;
  };

  // With one candidate (plain k-means++) a cluster often gets two seeds and another none, which no
  // iteration repairs; a few candidates make that rare.
  const int trials = 2 + static_cast<int>(std::log(static_cast<double>(k)));
  std::vector<Descriptor> centres{all[members[uniformBelow(rng, n)]]};
  std::vector<std::uint64_t> nearest_sq = squaredDistances(centres[0], {});
  while (centres.size() < static_cast<std::size_t>(k)) {
    std::uint64_t total = 0;
    for (const std::uint64_t d : nearest_sq) total += d;
    if (total == 0) break;  // every member equals a centre
    std::uint64_t best_potential = 0;
    std::vector<std::uint64_t> best_sq;
    std::size_t best = 0;
    for (int trial = 0; trial < trials; ++trial) {
      const std::uint64_t target = uniformBelow(rng, total);
      std::uint64_t cumulative = 0;
      std::size_t candidate = 0;
      while ((cumulative += nearest_sq[candidate]) <= target) ++candidate;
      std::vector<std::uint64_t> sq = squaredDistances(all[members[candidate]], nearest_sq);
      std::uint64_t potential = 0;
      for (const std::uint64_t d : sq) potential += d;
      if (trial == 0 || potential < best_potential) {
        best_potential = potential;
        best_sq = std::move(sq);
        best = candidate;
      }
    }
    centres.push_back(all[members[best]]);
    nearest_sq = std::move(best_sq);
  }

  const std::size_t m = centres.size();
  std::vector<std::uint32_t> assignment(n, 0);
  const auto assign = [&] {
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t best = 0;
      int best_distance = distance(i, centres[0]);
      for (std::size_t c = 1; c < m; ++c) {
        const int d = distance(i, centres[c]);
        if (d < best_distance) {
          best_distance = d;
          best = static_cast<std::uint32_t>(c);
        }
      }
      changed |= assignment[i] != best;
      assignment[i] = best;
    }
    return changed;
  };
  assign();
  // The assignment comes last, so the children hold exactly the members closest to their centres, as
  // word() will descend.
  std::vector<int> bit_counts(m * kDescriptorBits);
  std::vector<int> sizes(m);
  for (int iteration = 0; iteration < iterations && m > 1; ++iteration) {
    std::fill(bit_counts.begin(), bit_counts.end(), 0);
    std::fill(sizes.begin(), sizes.end(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      int* counts = &bit_counts[assignment[i] * kDescriptorBits];
      ++sizes[assignment[i]];
      const unsigned char* bytes = all[members[i]].data();
      for (int byte = 0; byte < kOrbDescriptorBytes; ++byte) {
        for (unsigned bits = bytes[byte]; bits != 0; bits &= bits - 1) ++counts[8 * byte + std::countr_zero(bits)];
      }
    }
    for (std::size_t c = 0; c < m; ++c) {
      if (sizes[c] == 0) continue;  // keeps its centre; dropped below if still empty
      Descriptor centre{};
      for (int bit = 0; bit < kDescriptorBits; ++bit) {
        if (2 * bit_counts[c * kDescriptorBits + bit] > sizes[c]) {
          centre[bit / 8] |= static_cast<unsigned char>(1u << (bit % 8));
        }
      }
      centres[c] = centre;
    }
    if (!assign()) break;
  }

  Clusters clusters;
  std::vector<std::vector<std::uint32_t>> grouped(m);
  for (std::size_t i = 0; i < n; ++i) grouped[assignment[i]].push_back(members[i]);
  for (std::size_t c = 0; c < m; ++c) {
    if (grouped[c].empty()) continue;
    clusters.centres.push_back(centres[c]);
    clusters.members.push_back(std::move(grouped[c]));
  }
  return clusters;
}

// Little-endian encoding, whatever the host.
void putU32(std::string& out, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}
void putF64(std::string& out, double value) {
  const auto bits = std::bit_cast<std::uint64_t>(value);
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((bits >> (8 * i)) & 0xff));
}

Error truncated(std::size_t size, const std::string& path) {
  return Error(path, "", "truncated vocabulary file (" + std::to_string(size) + " bytes)");
}

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}

  const char* take(std::size_t n) {
    if (bytes_.size() - offset_ < n) throw truncated(bytes_.size(), path_);
    const char* data = bytes_.data() + offset_;
    offset_ += n;
    return data;
  }
  std::uint64_t unsignedValue(std::size_t n) {
    const auto* data = reinterpret_cast<const unsigned char*>(take(n));
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < n; ++i) value |= static_cast<std::uint64_t>(data[i]) << (8 * i);
    return value;
  }
  std::uint32_t u32() { return static_cast<std::uint32_t>(unsignedValue(4)); }
  std::uint8_t u8() { return static_cast<std::uint8_t>(unsignedValue(1)); }
  double f64() { return std::bit_cast<double>(unsignedValue(8)); }
  bool atEnd() const { return offset_ == bytes_.size(); }

 private:
  const std::string& bytes_;
  const std::string& path_;
  std::size_t offset_ = 0;
};

}  // namespace

OrbVocabulary OrbVocabulary::train(const std::vector<cv::Mat>& descriptors_per_image,
                                   const VocabularyTrainParams& params) {
  const std::string source = "vocabulary training";
  if (params.branching < 2 || params.branching > kMaxBranching) throw Error(source, "", "branching must lie in [2, 64]");
  if (params.levels < 1 || params.levels > kMaxLevels) throw Error(source, "", "levels must lie in [1, 8]");
  if (params.kmeans_iterations < 1 || params.kmeans_iterations > 1000) {
    throw Error(source, "", "kmeans_iterations must lie in [1, 1000]");
  }
  std::vector<Descriptor> all;
  std::size_t images_with_features = 0;
  for (std::size_t i = 0; i < descriptors_per_image.size(); ++i) {
    const cv::Mat& descriptors = descriptors_per_image[i];
    checkDescriptorMatrix(descriptors, source + ", image " + std::to_string(i));
    images_with_features += descriptors.rows > 0 ? 1 : 0;
    for (int r = 0; r < descriptors.rows; ++r) {
      Descriptor d;
      std::memcpy(d.data(), descriptors.ptr<unsigned char>(r), d.size());
      all.push_back(d);
    }
  }
  if (all.empty()) throw Error(source, "", "no descriptors to train on");

  OrbVocabulary vocabulary;
  vocabulary.branching_ = params.branching;
  vocabulary.levels_ = params.levels;
  std::mt19937_64 rng(params.seed);
  // Breadth first: the children of each node are appended as one block, in the order the nodes are
  // split, which is the layout the file stores.
  struct Pending {
    std::size_t node;
    int depth;
    std::vector<std::uint32_t> members;
  };
  std::deque<Pending> queue;
  queue.push_back({0, 0, std::vector<std::uint32_t>(all.size())});
  for (std::uint32_t i = 0; i < all.size(); ++i) queue.front().members[i] = i;
  vocabulary.nodes_.emplace_back();
  while (!queue.empty()) {
    Pending job = std::move(queue.front());
    queue.pop_front();
    if (job.depth == params.levels) continue;
    Clusters clusters = kMajority(all, job.members, params.branching, params.kmeans_iterations, rng);
    if (clusters.centres.size() < 2) continue;  // one distinct descriptor: a leaf
    vocabulary.nodes_[job.node].child_count = static_cast<std::uint32_t>(clusters.centres.size());
    for (std::size_t c = 0; c < clusters.centres.size(); ++c) {
      Node child;
      child.descriptor = clusters.centres[c];
      queue.push_back({vocabulary.nodes_.size(), job.depth + 1, std::move(clusters.members[c])});
      vocabulary.nodes_.push_back(child);
    }
  }
  vocabulary.linkNodes();

  std::vector<std::size_t> images_containing(vocabulary.wordCount(), 0);
  for (const cv::Mat& descriptors : descriptors_per_image) {
    std::set<WordId> words;
    for (int r = 0; r < descriptors.rows; ++r) words.insert(vocabulary.word(descriptors.ptr<unsigned char>(r)));
    for (const WordId w : words) ++images_containing[w];
  }
  for (std::size_t w = 0; w < images_containing.size(); ++w) {
    vocabulary.weights_[w] = std::log(static_cast<double>(images_with_features) /
                                      static_cast<double>(std::max<std::size_t>(1, images_containing[w])));
  }
  return vocabulary;
}

void OrbVocabulary::linkNodes() {
  std::uint32_t next_child = 1;
  WordId next_word = 0;
  for (Node& node : nodes_) {
    node.first_child = next_child;
    next_child += node.child_count;
    if (node.child_count == 0) node.word = next_word++;
  }
  weights_.assign(next_word, 0.0);
}

OrbVocabulary OrbVocabulary::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "", "cannot open the vocabulary file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Reader reader(bytes, path);
  // A file shorter than the magic but starting like it is a truncated vocabulary, not another file.
  if (std::memcmp(bytes.data(), kMagic, std::min(bytes.size(), sizeof(kMagic))) != 0) {
    throw Error(path, "", "not a vocabulary file (no MVPVOC magic)");
  }
  reader.take(sizeof(kMagic));
  const std::uint32_t version = reader.u32();
  if (version != kVersion) {
    throw Error(path, "", "unsupported vocabulary version " + std::to_string(version) + " (expected 1)");
  }

  OrbVocabulary vocabulary;
  const std::uint32_t branching = reader.u32();
  const std::uint32_t levels = reader.u32();
  if (branching < 2 || branching > kMaxBranching || levels < 1 || levels > kMaxLevels) {
    throw Error(path, "", "branching " + std::to_string(branching) + " or levels " + std::to_string(levels) +
                              " out of range");
  }
  vocabulary.branching_ = static_cast<int>(branching);
  vocabulary.levels_ = static_cast<int>(levels);
  const std::uint32_t node_count = reader.u32();
  if (node_count == 0) throw Error(path, "", "the vocabulary has no nodes");
  // Bounded before allocating: each node takes 33 bytes of the file.
  if (node_count > bytes.size() / (1 + kOrbDescriptorBytes)) throw truncated(bytes.size(), path);
  vocabulary.nodes_.resize(node_count);
  std::uint64_t children = 0;
  for (Node& node : vocabulary.nodes_) {
    node.child_count = reader.u8();
    std::memcpy(node.descriptor.data(), reader.take(kOrbDescriptorBytes), kOrbDescriptorBytes);
    if (node.child_count > branching) throw Error(path, "", "a node has more children than the branching");
    children += node.child_count;
  }
  // The counts must describe a tree in breadth-first order: every node but the root a child, every
  // node's children after it, no deeper than `levels`.
  if (children + 1 != node_count) throw Error(path, "", "the node child counts do not form a tree");
  vocabulary.linkNodes();
  std::vector<std::uint32_t> depth(node_count, 0);
  for (std::uint32_t i = 0; i < node_count; ++i) {
    const Node& node = vocabulary.nodes_[i];
    if (node.child_count == 0) continue;
    if (node.first_child <= i) throw Error(path, "", "the node child counts do not form a tree");
    if (depth[i] + 1 > levels) throw Error(path, "", "the tree is deeper than its levels");
    for (std::uint32_t c = node.first_child; c < node.first_child + node.child_count; ++c) depth[c] = depth[i] + 1;
  }

  const std::uint32_t word_count = reader.u32();
  if (word_count != vocabulary.wordCount()) {
    throw Error(path, "", std::to_string(word_count) + " word weights for " + std::to_string(vocabulary.wordCount()) +
                              " leaves");
  }
  for (double& weight : vocabulary.weights_) {
    weight = reader.f64();
    if (!std::isfinite(weight) || weight < 0.0) throw Error(path, "", "a word weight is negative or not finite");
  }
  if (!reader.atEnd()) throw Error(path, "", "unexpected data after the word weights");
  return vocabulary;
}

void OrbVocabulary::save(const std::string& path) const {
  std::string bytes(kMagic, sizeof(kMagic));
  putU32(bytes, kVersion);
  putU32(bytes, static_cast<std::uint32_t>(branching_));
  putU32(bytes, static_cast<std::uint32_t>(levels_));
  putU32(bytes, static_cast<std::uint32_t>(nodes_.size()));
  for (const Node& node : nodes_) {
    bytes.push_back(static_cast<char>(node.child_count));
    bytes.append(reinterpret_cast<const char*>(node.descriptor.data()), node.descriptor.size());
  }
  putU32(bytes, static_cast<std::uint32_t>(weights_.size()));
  for (const double weight : weights_) putF64(bytes, weight);
  writeTextFileAtomically(path, bytes);
}

WordId OrbVocabulary::word(const unsigned char* descriptor) const {
  const Node* node = &nodes_[0];
  while (node->child_count > 0) {
    const Node* best = &nodes_[node->first_child];
    int best_distance = descriptorDistance(descriptor, best->descriptor.data());
    for (std::uint32_t c = node->first_child + 1; c < node->first_child + node->child_count; ++c) {
      const int d = descriptorDistance(descriptor, nodes_[c].descriptor.data());
      if (d < best_distance) {
        best_distance = d;
        best = &nodes_[c];
      }
    }
    node = best;
  }
  return node->word;
}

BowVector OrbVocabulary::transform(const cv::Mat& descriptors) const {
  checkDescriptorMatrix(descriptors, "vocabulary transform");
  BowVector bow;
  for (int r = 0; r < descriptors.rows; ++r) bow[word(descriptors.ptr<unsigned char>(r))] += 1.0;
  double sum = 0.0;
  for (auto it = bow.begin(); it != bow.end();) {
    it->second *= weights_[it->first] / descriptors.rows;
    sum += it->second;
    // A word of idf 0 (in every training image) says nothing about the place.
    it = it->second > 0.0 ? std::next(it) : bow.erase(it);
  }
  for (auto& [word, weight] : bow) weight /= sum;
  return bow;
}

double OrbVocabulary::score(const BowVector& a, const BowVector& b) {
  double norm_a = 0.0, norm_b = 0.0;
  for (const auto& [word, weight] : a) norm_a += std::abs(weight);
  for (const auto& [word, weight] : b) norm_b += std::abs(weight);
  if (norm_a == 0.0 || norm_b == 0.0) return 0.0;
  double l1 = 0.0;
  auto ia = a.begin();
  auto ib = b.begin();
  while (ia != a.end() || ib != b.end()) {
    if (ib == b.end() || (ia != a.end() && ia->first < ib->first)) {
      l1 += std::abs(ia++->second) / norm_a;
    } else if (ia == a.end() || ib->first < ia->first) {
      l1 += std::abs(ib++->second) / norm_b;
    } else {
      l1 += std::abs(ia++->second / norm_a - ib++->second / norm_b);
    }
  }
  return std::clamp(1.0 - 0.5 * l1, 0.0, 1.0);
}

}  // namespace mvp
