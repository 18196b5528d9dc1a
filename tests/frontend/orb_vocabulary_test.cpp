#include "frontend/place_recognition/orb_vocabulary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "core/error.hpp"
#include "frontend/features/orb_extractor.hpp"
#include "tests/frontend/rendered_demo.hpp"
#include "tests/frontend/synthetic_descriptors.hpp"
#include "tests/support/shared_data.hpp"

namespace mvp {
namespace {

constexpr int kGroups = 6;
constexpr int kCentres = kGroups * kGroups;

// 30 images, each holding copies of about half of the centres with one bit flipped.
std::vector<cv::Mat> clusteredImages(const cv::Mat& centres, std::mt19937_64& rng) {
  std::vector<cv::Mat> images;
  for (int i = 0; i < 30; ++i) images.push_back(test::noisyImage(centres, test::randomSubset(centres.rows, 0.5, rng), 6, 1, rng));
  return images;
}

struct Trained {
  cv::Mat centres;
  std::vector<cv::Mat> images;
  OrbVocabulary vocabulary;
};

const Trained& trained() {
  static const Trained t = [] {
    std::mt19937_64 rng(5);
    cv::Mat centres = test::groupedCentres(kGroups, kGroups, 16, rng);
    std::vector<cv::Mat> images = clusteredImages(centres, rng);
    OrbVocabulary vocabulary = OrbVocabulary::train(images, {.branching = kGroups, .levels = 2});
    return Trained{centres, std::move(images), std::move(vocabulary)};
  }();
  return t;
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

TEST(OrbVocabulary, TrainingOnNoisyClustersGivesOneWordPerCentre) {
  const Trained& t = trained();
  EXPECT_EQ(t.vocabulary.branching(), kGroups);
  EXPECT_EQ(t.vocabulary.levels(), 2);
  EXPECT_EQ(t.vocabulary.wordCount(), static_cast<std::size_t>(kCentres));
  std::mt19937_64 rng(99);
  std::set<WordId> words;
  for (int c = 0; c < kCentres; ++c) {
    const WordId word = t.vocabulary.word(t.centres.ptr<unsigned char>(c));
    words.insert(word);
    for (int k = 0; k < 20; ++k) {
      // Fresh copies, never seen in training, noisier than the training ones.
      EXPECT_EQ(t.vocabulary.word(test::noisyCopy(t.centres.row(c), 3, rng).ptr<unsigned char>(0)), word) << "centre " << c;
    }
  }
  EXPECT_EQ(words.size(), static_cast<std::size_t>(kCentres));
}

TEST(OrbVocabulary, NodesWithFewerDescriptorsThanBranchingGetOneLeafEach) {
  std::mt19937_64 rng(3);
  const cv::Mat three = test::randomCentres(3, rng);
  cv::Mat repeated;
  for (int k = 0; k < 4; ++k) repeated.push_back(three);
  const OrbVocabulary vocabulary = OrbVocabulary::train({repeated, three.rowRange(0, 1)}, {.branching = 10, .levels = 4});
  EXPECT_EQ(vocabulary.wordCount(), 3u);
  std::set<WordId> words;
  for (int r = 0; r < 3; ++r) words.insert(vocabulary.word(three.ptr<unsigned char>(r)));
  EXPECT_EQ(words.size(), 3u);

  const OrbVocabulary single = OrbVocabulary::train({three.rowRange(1, 2), three.rowRange(1, 2)}, {});
  EXPECT_EQ(single.wordCount(), 1u);
  EXPECT_EQ(single.word(three.ptr<unsigned char>(0)), 0u);
}

TEST(OrbVocabulary, IdfCountsTheImagesHoldingAWord) {
  std::mt19937_64 rng(4);
  const cv::Mat centres = test::randomCentres(2, rng);
  const cv::Mat both = test::noisyImage(centres, {0, 1}, 5, 1, rng);
  std::vector<cv::Mat> images{both, cv::Mat()};  // an image without features does not count
  for (int i = 0; i < 3; ++i) images.push_back(test::noisyImage(centres, {0}, 5, 1, rng));
  const OrbVocabulary vocabulary = OrbVocabulary::train(images, {.branching = 2, .levels = 1});
  ASSERT_EQ(vocabulary.wordCount(), 2u);
  const WordId everywhere = vocabulary.word(centres.ptr<unsigned char>(0));
  const WordId rare = vocabulary.word(centres.ptr<unsigned char>(1));
  EXPECT_EQ(vocabulary.weight(everywhere), 0.0);
  EXPECT_DOUBLE_EQ(vocabulary.weight(rare), std::log(4.0));
  // The word in every image carries no weight and is left out.
  const BowVector bow = vocabulary.transform(both);
  ASSERT_EQ(bow.size(), 1u);
  EXPECT_DOUBLE_EQ(bow.at(rare), 1.0);
}

TEST(OrbVocabulary, TransformIsTfIdfL1Normalized) {
  const Trained& t = trained();
  const cv::Mat& image = t.images[7];
  const BowVector bow = t.vocabulary.transform(image);
  ASSERT_FALSE(bow.empty());
  std::map<WordId, int> counts;
  for (int r = 0; r < image.rows; ++r) ++counts[t.vocabulary.word(image.ptr<unsigned char>(r))];
  double sum = 0.0;
  for (const auto& [word, count] : counts) sum += t.vocabulary.weight(word) * count / image.rows;
  double total = 0.0;
  for (const auto& [word, weight] : bow) {
    EXPECT_GT(weight, 0.0);
    EXPECT_NEAR(weight, t.vocabulary.weight(word) * counts.at(word) / image.rows / sum, 1e-12);
    total += weight;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_TRUE(t.vocabulary.transform(cv::Mat()).empty());
}

TEST(OrbVocabulary, ScoreIsOneForIdenticalZeroForDisjointAndSymmetric) {
  const BowVector a{{1, 0.5}, {2, 0.5}};
  const BowVector b{{2, 0.5}, {3, 0.5}};
  const BowVector c{{7, 0.25}, {8, 0.75}};
  EXPECT_DOUBLE_EQ(OrbVocabulary::score(a, a), 1.0);
  EXPECT_DOUBLE_EQ(OrbVocabulary::score(a, c), 0.0);
  EXPECT_DOUBLE_EQ(OrbVocabulary::score(a, b), 0.5);
  EXPECT_DOUBLE_EQ(OrbVocabulary::score(b, a), OrbVocabulary::score(a, b));
  EXPECT_DOUBLE_EQ(OrbVocabulary::score(a, {{1, 2.0}, {2, 2.0}}), 1.0);  // the norms are divided out
  EXPECT_EQ(OrbVocabulary::score(a, {}), 0.0);
  const Trained& t = trained();
  const BowVector x = t.vocabulary.transform(t.images[1]);
  const BowVector y = t.vocabulary.transform(t.images[2]);
  EXPECT_DOUBLE_EQ(OrbVocabulary::score(x, y), OrbVocabulary::score(y, x));
  EXPECT_GT(OrbVocabulary::score(x, y), 0.0);
  EXPECT_LT(OrbVocabulary::score(x, y), 1.0);
}

TEST(OrbVocabulary, SaveAndLoadGiveTheSameWordsAndVectors) {
  const Trained& t = trained();
  const std::string dir = test::scratchDir();
  t.vocabulary.save(dir + "/voc.bin");
  EXPECT_FALSE(std::filesystem::exists(dir + "/voc.bin.tmp"));
  const OrbVocabulary loaded = OrbVocabulary::load(dir + "/voc.bin");
  EXPECT_EQ(loaded.wordCount(), t.vocabulary.wordCount());
  EXPECT_EQ(loaded.branching(), kGroups);
  EXPECT_EQ(loaded.levels(), 2);
  std::mt19937_64 rng(8);
  for (int k = 0; k < 500; ++k) {
    const cv::Mat d = test::randomCentres(1, rng);
    EXPECT_EQ(loaded.word(d.ptr<unsigned char>(0)), t.vocabulary.word(d.ptr<unsigned char>(0)));
  }
  for (const cv::Mat& image : t.images) EXPECT_EQ(loaded.transform(image), t.vocabulary.transform(image));
  loaded.save(dir + "/again.bin");
  EXPECT_EQ(readBytes(dir + "/again.bin"), readBytes(dir + "/voc.bin"));
}

// Loading `path` throws mvp::Error whose message starts with the path and holds `problem`.
void expectLoadError(const std::string& path, const std::string& problem) {
  try {
    OrbVocabulary::load(path);
    ADD_FAILURE() << "loaded " << path;
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << message;
  }
}

TEST(OrbVocabulary, LoadErrorsNameTheFile) {
  const std::string dir = test::scratchDir();
  trained().vocabulary.save(dir + "/voc.bin");
  const std::string bytes = readBytes(dir + "/voc.bin");
  expectLoadError(dir + "/missing.bin", "cannot open");
  writeBytes(dir + "/truncated.bin", bytes.substr(0, bytes.size() / 2));
  expectLoadError(dir + "/truncated.bin", "truncated");
  writeBytes(dir + "/short.bin", bytes.substr(0, 3));
  expectLoadError(dir + "/short.bin", "truncated");
  writeBytes(dir + "/empty.bin", "");
  expectLoadError(dir + "/empty.bin", "truncated");
  writeBytes(dir + "/magic.bin", "DBOW2V" + bytes.substr(6));
  expectLoadError(dir + "/magic.bin", "magic");
  std::string version = bytes;
  version[6] = 2;
  writeBytes(dir + "/version.bin", version);
  expectLoadError(dir + "/version.bin", "version 2");
  writeBytes(dir + "/trailing.bin", bytes + "x");
  expectLoadError(dir + "/trailing.bin", "after");
}

TEST(OrbVocabulary, TrainingIsDeterministicForASeed) {
  std::mt19937_64 rng(5);
  const cv::Mat centres = test::randomCentres(kCentres, rng);  // no structure: many close calls
  const std::vector<cv::Mat> images = clusteredImages(centres, rng);
  const VocabularyTrainParams params{.branching = 6, .levels = 3, .seed = 17};
  const OrbVocabulary a = OrbVocabulary::train(images, params);
  const OrbVocabulary b = OrbVocabulary::train(images, params);
  const std::string dir = test::scratchDir();
  a.save(dir + "/a.bin");
  b.save(dir + "/b.bin");
  EXPECT_EQ(readBytes(dir + "/a.bin"), readBytes(dir + "/b.bin"));
  for (const cv::Mat& image : images) {
    for (int r = 0; r < image.rows; ++r) ASSERT_EQ(a.word(image.ptr<unsigned char>(r)), b.word(image.ptr<unsigned char>(r)));
  }
}

TEST(OrbVocabulary, TrainingRejectsBadInput) {
  std::mt19937_64 rng(6);
  const cv::Mat good = test::randomCentres(20, rng);
  EXPECT_THROW(OrbVocabulary::train({}, {}), Error);
  EXPECT_THROW(OrbVocabulary::train({cv::Mat(), cv::Mat(0, 32, CV_8UC1)}, {}), Error);
  EXPECT_THROW(OrbVocabulary::train({cv::Mat(5, 32, CV_32FC1)}, {}), Error);
  EXPECT_THROW(OrbVocabulary::train({cv::Mat(5, 16, CV_8UC1)}, {}), Error);
  EXPECT_THROW(OrbVocabulary::train({good}, {.branching = 1}), Error);
  EXPECT_THROW(OrbVocabulary::train({good}, {.levels = 0}), Error);
  EXPECT_THROW(OrbVocabulary::train({good}, {.kmeans_iterations = 0}), Error);
  EXPECT_THROW(trained().vocabulary.transform(cv::Mat(5, 16, CV_8UC1)), Error);
}

// The shipped vocabulary on ORB features of rendered demo frames: a frame resembles the next one more
// than one seconds away.
TEST(OrbVocabulary, ShippedVocabularyFindsTheNextFrameMoreSimilarThanAFarOne) {
  const OrbVocabulary vocabulary = OrbVocabulary::load(std::string(MVP_SOURCE_DIR) + "/configs/vocabulary/orb_k10_l4.bin");
  EXPECT_EQ(vocabulary.branching(), 10);
  EXPECT_EQ(vocabulary.levels(), 4);
  const test::RenderedDemo& demo = test::renderedDemo();
  const OrbExtractor extractor;
  const auto bow = [&](std::size_t camera, std::size_t frame) {
    return vocabulary.transform(extractor.extract(demo.image(camera, frame), demo.rig().camera(camera), 0).descriptors);
  };
  for (const std::size_t camera : {0u, 1u}) {
    const BowVector here = bow(camera, 30);
    const double next = OrbVocabulary::score(here, bow(camera, 31));
    const double far = OrbVocabulary::score(here, bow(camera, 100));
    EXPECT_GT(next, far + 0.2) << "camera " << camera << ": next " << next << ", far " << far;
  }
}

}  // namespace
}  // namespace mvp
