// Localisation against spectral feature places (feature_place_map.h): the
// right one of several synthetic places wins, and a spectral order beats
// the static map on places built so that the static map confuses them.
#include <gtest/gtest.h>

#include <random>

#include "evermap/core/error.h"
#include "evermap/temporal/feature_place_map.h"
#include "evermap/temporal/frame.h"
#include "feature_scene.h"

namespace evermap::temporal {
namespace {

using testing::At;
using testing::Presence;
using testing::SceneFeature;

// Observes every place every 30 minutes for two weeks (each place a few
// minutes after the previous one, as a patrol would).
FeaturePlaceMap TrainMap(const std::vector<std::vector<SceneFeature>>& scenes, uint64_t seed,
                         FeaturePlaceConfig config = {}) {
  FeaturePlaceMap map(config);
  for (size_t i = 0; i < scenes.size(); ++i) map.AddPlace({"place" + std::to_string(i), {}});
  std::mt19937_64 rng(seed);
  for (double h = 0; h < 14 * 24; h += 0.5) {
    for (size_t i = 0; i < scenes.size(); ++i) {
      const Ticks t = At(0, h + 0.05 * static_cast<double>(i));
      map.AddObservation(i, t, testing::Observe(scenes[i], t, rng));
    }
  }
  map.Fit();
  return map;
}

TEST(FeaturePlaceMap, PicksTheRightOfSeveralPlaces) {
  std::mt19937_64 rng(21);
  std::vector<std::vector<SceneFeature>> scenes;
  for (int i = 0; i < 4; ++i) {
    auto s = testing::RandomFeatures(30, Presence::kAlways, rng);
    const auto office = testing::RandomFeatures(20, Presence::kOfficeHours, rng);
    s.insert(s.end(), office.begin(), office.end());
    scenes.push_back(s);
  }
  const FeaturePlaceMap map = TrainMap(scenes, 5);
  ASSERT_TRUE(map.fitted());
  std::mt19937_64 obs(8);
  for (int order = 0; order <= 4; ++order) {
    for (double hour : {2.0, 10.0, 15.5, 21.0}) {
      const Ticks t = At(15, hour);  // the Tuesday after the training
      for (size_t i = 0; i < scenes.size(); ++i) {
        const FeatureLocalisation r = map.Localise(testing::Observe(scenes[i], t, obs), ToUnixSeconds(t), order);
        ASSERT_EQ(r.scores.size(), 4u);
        EXPECT_EQ(r.best, static_cast<int>(i)) << "order " << order << " hour " << hour;
        EXPECT_GE(r.scores[i].verified, 25u);
        for (size_t k = 0; k < scenes.size(); ++k) {
          if (k != i) {
            EXPECT_LT(r.scores[k].verified, r.scores[i].verified / 2);
          }
        }
      }
    }
  }
}

// Place 1 (A) has 12 permanent features and an object O (30 features) only
// during office hours; place 0 (B) has 12 other permanent features and the
// same object O all the time. The static map of A leaves O out (mean
// visibility 0.24 < 0.5) while B's keeps it, so an office-hours view of A
// matches B better: the static map confuses them. A spectral model of O at
// A predicts it during office hours and restores the right answer.
TEST(FeaturePlaceMap, SpectralOrderBeatsStaticWhereTheStaticMapConfusesTwoPlaces) {
  std::mt19937_64 rng(33);
  std::vector<SceneFeature> object = testing::RandomFeatures(30, Presence::kAlways, rng);
  std::vector<SceneFeature> b = testing::RandomFeatures(12, Presence::kAlways, rng);
  b.insert(b.end(), object.begin(), object.end());
  std::vector<SceneFeature> a = testing::RandomFeatures(12, Presence::kAlways, rng);
  for (SceneFeature f : object) {
    f.presence = Presence::kOfficeHours;
    a.push_back(f);
  }
  // The threshold rule: with top_k (the default, k = 500) every place offers
  // its whole 42-feature set and the models could not make a difference.
  FeaturePlaceConfig config;
  config.prediction.rule = PredictionRule::kThreshold;
  const FeaturePlaceMap map = TrainMap({b, a}, 6, config);
  std::mt19937_64 obs(9);
  std::vector<int> errors(5, 0);
  int office_queries_at_a = 0;
  for (int order = 0; order <= 4; ++order) {
    for (double hour = 0.25; hour < 24; hour += 1.0) {
      const Ticks t = At(15, hour);  // Tuesday
      for (int place : {0, 1}) {
        const FeatureLocalisation r =
            map.Localise(testing::Observe(place == 0 ? b : a, t, obs), ToUnixSeconds(t), order);
        if (r.best != place) ++errors[static_cast<size_t>(order)];
        if (order == 0 && place == 1 && testing::ObjectPresent(t)) ++office_queries_at_a;
      }
    }
  }
  // The static map errs on every office-hours view of A (8 of 48 queries),
  // order 3 and 4 (daily and weekly components) on none.
  EXPECT_EQ(office_queries_at_a, 8);
  EXPECT_EQ(errors[0], 8);
  EXPECT_EQ(errors[3], 0);
  EXPECT_EQ(errors[4], 0);
  for (int order = 1; order <= 4; ++order) EXPECT_LE(errors[static_cast<size_t>(order)], errors[0]) << order;
}

TEST(FeaturePlaceMap, ContractErrors) {
  FeaturePlaceMap map;
  map.AddPlace({"kitchen", {}});
  EXPECT_THROW(map.AddPlace({"kitchen", {}}), UsageError);
  EXPECT_THROW(map.AddPlace({"", {}}), UsageError);
  EXPECT_EQ(map.IndexOf("kitchen"), 0);
  EXPECT_EQ(map.Find("sofa"), nullptr);
  vision::FeatureSet empty;
  EXPECT_THROW((void)map.Localise(empty, 0.0, 0), UsageError);  // not fitted
  map.Fit();
  EXPECT_EQ(map.Localise(empty, 0.0, 0).best, -1);
  EXPECT_THROW((void)map.Localise(empty, 0.0, 5), UsageError);
  FeaturePlaceConfig bad;
  bad.prediction.threshold = 0;
  EXPECT_THROW(FeaturePlaceMap{bad}, ConfigError);
  EXPECT_THROW(map.SetRuntimeOptions(bad), ConfigError);
}

}  // namespace
}  // namespace evermap::temporal
