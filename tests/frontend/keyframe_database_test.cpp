#include "frontend/place_recognition/keyframe_database.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>

#include "core/error.hpp"
#include "tests/frontend/synthetic_descriptors.hpp"

namespace mvp {
namespace {

constexpr int kGroups = 6;
constexpr int kKeyFrames = 12;

// A vocabulary trained on keyframe images (noisy copies of random subsets of the centres), and a
// database of those keyframes, ids 100, 101, ...
class KeyFrameDatabaseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::mt19937_64 rng(21);
    centres_ = test::groupedCentres(kGroups, kGroups, 16, rng);
    std::vector<cv::Mat> images;
    for (int k = 0; k < kKeyFrames; ++k) {
      subsets_.push_back(test::randomSubset(centres_.rows, 0.3, rng));
      images.push_back(test::noisyImage(centres_, subsets_.back(), 4, 1, rng));
    }
    vocabulary_.emplace(OrbVocabulary::train(images, {.branching = kGroups, .levels = 2}));
    for (int k = 0; k < kKeyFrames; ++k) database_.add(id(k), vocabulary_->transform(images[static_cast<std::size_t>(k)]));
  }

  static KeyFrameId id(int k) { return 100 + static_cast<KeyFrameId>(k); }

  // Another noisy view of keyframe k's place.
  BowVector revisit(int k, std::uint64_t seed) const {
    std::mt19937_64 rng(seed);
    return vocabulary_->transform(test::noisyImage(centres_, subsets_[static_cast<std::size_t>(k)], 4, 3, rng));
  }

  cv::Mat centres_;
  std::vector<std::vector<int>> subsets_;
  std::optional<OrbVocabulary> vocabulary_;
  KeyFrameDatabase database_;
};

TEST_F(KeyFrameDatabaseTest, TheRevisitedKeyFrameComesFirst) {
  ASSERT_EQ(database_.size(), static_cast<std::size_t>(kKeyFrames));
  for (int k = 0; k < kKeyFrames; ++k) {
    const BowVector query = revisit(k, 1000 + static_cast<std::uint64_t>(k));
    const std::vector<PlaceCandidate> found = database_.query(query, 0.0, 100, {});
    ASSERT_FALSE(found.empty());
    EXPECT_EQ(found.front().keyframe, id(k));
    EXPECT_GT(found.front().score, 0.5);
    for (std::size_t i = 0; i < found.size(); ++i) {
      EXPECT_NEAR(found[i].score, OrbVocabulary::score(query, database_.bow(found[i].keyframe)), 1e-12);
      if (i > 0) {
        EXPECT_LE(found[i].score, found[i - 1].score);
      }
    }
  }
}

TEST_F(KeyFrameDatabaseTest, AcceptMinScoreAndMaxResultsFilter) {
  const BowVector query = revisit(3, 7);
  const std::vector<PlaceCandidate> all = database_.query(query, 0.0, 100, {});
  ASSERT_GE(all.size(), 3u);
  const std::vector<PlaceCandidate> others =
      database_.query(query, 0.0, 100, [](KeyFrameId keyframe) { return keyframe != id(3); });
  ASSERT_EQ(others.size(), all.size() - 1);
  for (const PlaceCandidate& c : others) EXPECT_NE(c.keyframe, id(3));
  EXPECT_EQ(others.front().keyframe, all[1].keyframe);

  const double bar = all[1].score;
  const std::vector<PlaceCandidate> strong = database_.query(query, bar, 100, {});
  EXPECT_EQ(strong.size(), 2u + static_cast<std::size_t>(std::count_if(all.begin() + 2, all.end(), [&](const PlaceCandidate& c) {
                                   return c.score >= bar;
                                 })));
  for (const PlaceCandidate& c : strong) EXPECT_GE(c.score, bar);
  EXPECT_TRUE(database_.query(query, 1.01, 100, {}).empty());

  const std::vector<PlaceCandidate> two = database_.query(query, 0.0, 2, {});
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].keyframe, all[0].keyframe);
  EXPECT_EQ(two[1].keyframe, all[1].keyframe);
}

TEST_F(KeyFrameDatabaseTest, OnlyKeyFramesSharingAWordAreReturned) {
  const BowVector query = revisit(0, 3);
  for (const PlaceCandidate& c : database_.query(query, 0.0, 100, {})) {
    bool shares = false;
    for (const auto& [word, weight] : database_.bow(c.keyframe)) shares |= query.contains(word);
    EXPECT_TRUE(shares) << c.keyframe;
  }
  EXPECT_TRUE(database_.query({{999999, 1.0}}, 0.0, 100, {}).empty());
  EXPECT_TRUE(database_.query({}, 0.0, 100, {}).empty());
}

TEST_F(KeyFrameDatabaseTest, EraseRemovesTheKeyFrame) {
  const BowVector query = revisit(5, 11);
  database_.erase(id(5));
  database_.erase(999);  // unknown: no-op
  EXPECT_FALSE(database_.contains(id(5)));
  EXPECT_EQ(database_.size(), static_cast<std::size_t>(kKeyFrames - 1));
  EXPECT_THROW(database_.bow(id(5)), Error);
  for (const PlaceCandidate& c : database_.query(query, 0.0, 100, {})) EXPECT_NE(c.keyframe, id(5));
}

TEST_F(KeyFrameDatabaseTest, AddReplacesAnEntryAndTiesGoByIdAscending) {
  const BowVector place = database_.bow(id(2));
  database_.add(id(9), place);  // keyframe 9 now holds keyframe 2's words
  EXPECT_EQ(database_.size(), static_cast<std::size_t>(kKeyFrames));
  EXPECT_EQ(database_.bow(id(9)), place);
  const std::vector<PlaceCandidate> found = database_.query(place, 0.0, 100, {});
  ASSERT_GE(found.size(), 2u);
  EXPECT_EQ(found[0].keyframe, id(2));
  EXPECT_EQ(found[1].keyframe, id(9));
  EXPECT_DOUBLE_EQ(found[0].score, found[1].score);
  EXPECT_NEAR(found[0].score, 1.0, 1e-12);
  // Keyframe 9's old place no longer finds it.
  for (const PlaceCandidate& c : database_.query(revisit(9, 5), 0.0, 100, {})) {
    if (c.keyframe == id(9)) {
      EXPECT_LT(c.score, 0.5);
    }
  }
}

}  // namespace
}  // namespace mvp
