// Two-pass one-vs-many matching: the view that really matches the query is
// shortlisted first and matched exactly; with few views the result is the
// exhaustive one.
#include <gtest/gtest.h>

#include <random>

#include "evermap/core/error.h"
#include "evermap/vision/features.h"
#include "evermap/vision/view_shortlist.h"
#include "panorama_fixtures.h"

namespace evermap::vision {
namespace {

DescriptorMatrix RandomBinary(size_t rows, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  DescriptorMatrix m(DescriptorKind::kBinary, 32);
  std::uint8_t row[32];
  for (size_t i = 0; i < rows; ++i) {
    for (auto& b : row) b = static_cast<std::uint8_t>(rng());
    m.AppendBinary(row);
  }
  return m;
}

struct RealPair {
  SphericalView a, b;
};
const RealPair& Pair() {
  static const RealPair pair = [] {
    const cv::Mat pano = testing::PanoramaA();
    const EquirectCamera camera = EquirectCamera::SquarePixels(testing::kPanoWidth, testing::kPanoHeight);
    FeatureExtractor ex{FeatureOptions{}};
    return RealPair{ex.Extract(testing::View(pano), camera),
                    ex.Extract(testing::View(testing::ShiftColumns(pano, 211)), camera)};
  }();
  return pair;
}

TEST(ViewShortlist, FindsTheTrueViewAmongManyAndMatchesItExactly) {
  const DescriptorMatrix& query = Pair().b.descriptors();
  std::vector<DescriptorMatrix> stored;
  for (std::uint64_t k = 0; k < 300; ++k) stored.push_back(RandomBinary(1000, k + 1));
  constexpr size_t kTrue = 137;
  stored[kTrue] = Pair().a.descriptors();
  std::vector<const DescriptorMatrix*> views;
  for (const auto& s : stored) views.push_back(&s);

  const MatchOptions match;
  const ShortlistOptions options;
  const ShortlistResult r = MatchAgainstViewsShortlisted(query, views, match, options);
  ASSERT_EQ(r.views.size(), 300u);
  ASSERT_EQ(r.shortlist.size(), static_cast<size_t>(options.shortlist_size));
  EXPECT_EQ(r.shortlist.front(), kTrue);
  EXPECT_GT(r.probe_scores[kTrue], 50u);  // many of the 128 probe rows find their match
  EXPECT_EQ(r.views[kTrue].matches, MatchDescriptors(query, stored[kTrue], match));
  EXPECT_GT(r.views[kTrue].matches.size(), 300u);
  size_t with_matches = 0;
  for (const auto& v : r.views) with_matches += v.matches.empty() ? 0 : 1;
  EXPECT_LE(with_matches, r.shortlist.size());
  for (size_t i = 0; i < r.views.size(); ++i) EXPECT_EQ(r.views[i].view_index, i);
}

TEST(ViewShortlist, FewViewsGiveTheExhaustiveResult) {
  const DescriptorMatrix& query = Pair().b.descriptors();
  std::vector<DescriptorMatrix> stored = {RandomBinary(500, 9), Pair().a.descriptors(), RandomBinary(800, 10)};
  std::vector<const DescriptorMatrix*> views;
  for (const auto& s : stored) views.push_back(&s);
  const auto exhaustive = MatchAgainstViews(query, views, MatchOptions{});
  const ShortlistResult r = MatchAgainstViewsShortlisted(query, views, MatchOptions{}, ShortlistOptions{});
  ASSERT_EQ(r.views.size(), 3u);
  for (size_t v = 0; v < 3; ++v) EXPECT_EQ(r.views[v].matches, exhaustive[v].matches);
  EXPECT_EQ(r.shortlist.front(), 1u);
}

TEST(ViewShortlist, RejectsInvalidOptionsAndIncompatibleViews) {
  const DescriptorMatrix query = RandomBinary(10, 1);
  const DescriptorMatrix floats(DescriptorKind::kFloat, 128);
  const std::vector<const DescriptorMatrix*> views = {&floats};
  EXPECT_THROW(MatchAgainstViewsShortlisted(query, views, MatchOptions{}, ShortlistOptions{}), DataError);
  ShortlistOptions bad;
  bad.shortlist_size = 0;
  EXPECT_THROW(MatchAgainstViewsShortlisted(query, {}, MatchOptions{}, bad), ConfigError);
}

}  // namespace
}  // namespace evermap::vision
