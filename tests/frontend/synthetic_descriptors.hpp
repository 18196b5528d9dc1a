#pragma once
// Synthetic ORB descriptors for the vocabulary and database tests: random "place" centres, and images
// made of copies of some centres with a few bits flipped (the same corner seen again with noise).
#include <opencv2/core.hpp>
#include <random>
#include <vector>

namespace mvp::test {

inline cv::Mat randomCentres(int count, std::mt19937_64& rng) {
  cv::Mat centres(count, 32, CV_8UC1);
  for (int r = 0; r < count; ++r) {
    for (int c = 0; c < 32; ++c) centres.at<unsigned char>(r, c) = static_cast<unsigned char>(rng() & 0xff);
  }
  return centres;
}

// `descriptor` with `flips` distinct random bits flipped.
inline cv::Mat noisyCopy(const cv::Mat& descriptor, int flips, std::mt19937_64& rng) {
  cv::Mat copy = descriptor.clone();
  std::vector<int> bits(256);
  for (int b = 0; b < 256; ++b) bits[b] = b;
  for (int f = 0; f < flips; ++f) {
    std::swap(bits[f], bits[f + static_cast<int>(rng() % static_cast<std::uint64_t>(256 - f))]);
    copy.at<unsigned char>(0, bits[f] / 8) ^= static_cast<unsigned char>(1u << (bits[f] % 8));
  }
  return copy;
}

// `groups` x `per_group` centres, each `spread` bits away from its group's random centre: about
// 2 * spread bits from the others of its group, ~128 from other groups'. A two-level vocabulary of
// branching groups = per_group then has one word per centre, unless seeding missed a cluster.
inline cv::Mat groupedCentres(int groups, int per_group, int spread, std::mt19937_64& rng) {
  const cv::Mat group_centres = randomCentres(groups, rng);
  cv::Mat centres;
  for (int g = 0; g < groups; ++g) {
    for (int c = 0; c < per_group; ++c) centres.push_back(noisyCopy(group_centres.row(g), spread, rng));
  }
  return centres;
}

// `copies` noisy copies of each listed centre.
inline cv::Mat noisyImage(const cv::Mat& centres, const std::vector<int>& which, int copies, int flips,
                          std::mt19937_64& rng) {
  cv::Mat image;
  for (const int c : which) {
    for (int k = 0; k < copies; ++k) image.push_back(noisyCopy(centres.row(c), flips, rng));
  }
  return image;
}

// A random `fraction` of the `count` centres, in increasing order.
inline std::vector<int> randomSubset(int count, double fraction, std::mt19937_64& rng) {
  std::vector<int> subset;
  for (int c = 0; c < count; ++c) {
    if (static_cast<double>(rng() % 1000) < 1000.0 * fraction) subset.push_back(c);
  }
  return subset;
}

}  // namespace mvp::test
