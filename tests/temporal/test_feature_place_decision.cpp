// The decision of feature-place localisation (feature_place_map.h, step 5):
// verified correspondences first, tentative ones when no place can verify.
// Synthetic places with known features, so the right answer is known.
#include <gtest/gtest.h>

#include <random>

#include "evermap/temporal/feature_place_map.h"
#include "evermap/temporal/frame.h"
#include "feature_scene.h"

namespace evermap::temporal {
namespace {

using testing::At;
using testing::Presence;
using testing::SceneFeature;

class FeatureDecision : public ::testing::Test {
 protected:
  void SetUp() override {
    std::mt19937_64 rng(71);
    for (int i = 0; i < 3; ++i) scenes_.push_back(testing::RandomFeatures(40, Presence::kAlways, rng));
    for (size_t i = 0; i < scenes_.size(); ++i) map_.AddPlace({"place" + std::to_string(i), {}});
    std::mt19937_64 obs(72);
    for (double h = 0; h < 3 * 24; h += 1.0) {
      for (size_t i = 0; i < scenes_.size(); ++i) {
        const Ticks t = At(0, h + 0.1 * static_cast<double>(i));
        map_.AddObservation(i, t, testing::Observe(scenes_[i], t, obs));
      }
    }
    map_.Fit();
  }
  // A view of `n` of place `place`'s features (plus the default clutter).
  vision::FeatureSet View(size_t place, size_t n, std::mt19937_64& rng) const {
    const std::vector<SceneFeature> part(scenes_[place].begin(), scenes_[place].begin() + static_cast<long>(n));
    return testing::Observe(part, t_, rng);
  }
  std::vector<std::vector<SceneFeature>> scenes_;
  FeaturePlaceMap map_;
  Ticks t_ = At(3, 10.0);
};

TEST_F(FeatureDecision, TooFewCorrespondencesToVerifyStillPickThePlaceHoldingMost) {
  const int min_matches = map_.config().pose.min_matches;
  ASSERT_GT(min_matches, 6);
  std::mt19937_64 rng(73);
  for (size_t place = 0; place < scenes_.size(); ++place) {
    // 6 of the place's features: below min_matches, so no place can verify.
    const FeatureLocalisation r = map_.Localise(View(place, 6, rng), ToUnixSeconds(t_), 0);
    for (const FeaturePlaceScore& s : r.scores) EXPECT_EQ(s.verified, 0u);
    EXPECT_EQ(r.best, static_cast<int>(place));
    EXPECT_FALSE(r.verified);
    EXPECT_GE(r.scores[place].matches, 5u);
  }
}

TEST_F(FeatureDecision, NoCorrespondenceAnywhereIsNone) {
  std::mt19937_64 rng(74);
  const std::vector<SceneFeature> unseen = testing::RandomFeatures(30, Presence::kAlways, rng);
  const FeatureLocalisation r = map_.Localise(testing::Observe(unseen, t_, rng), ToUnixSeconds(t_), 0);
  for (const FeaturePlaceScore& s : r.scores) EXPECT_EQ(s.matches, 0u);
  EXPECT_EQ(r.best, -1);
  EXPECT_FALSE(r.verified);
}

// Place 2's features at scrambled bearings give it more tentative
// correspondences than place 0's, but no consistent geometry: the place
// with the verified ones wins.
TEST_F(FeatureDecision, VerifiedCorrespondencesOutrankTentativeOnes) {
  std::mt19937_64 rng(75);
  std::vector<SceneFeature> view(scenes_[0].begin(), scenes_[0].begin() + 14);
  for (size_t k = 0; k < 30; ++k) {
    SceneFeature f = scenes_[2][k];
    f.bearing = testing::RandomBearing(rng);
    view.push_back(f);
  }
  const FeatureLocalisation r = map_.Localise(testing::Observe(view, t_, rng), ToUnixSeconds(t_), 0);
  ASSERT_GT(r.scores[2].matches, r.scores[0].matches);
  EXPECT_GT(r.scores[0].verified, r.scores[2].verified);
  EXPECT_EQ(r.best, 0);
  EXPECT_TRUE(r.verified);
}

}  // namespace
}  // namespace evermap::temporal
