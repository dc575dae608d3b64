// Spectral feature places (feature_place.h): the synthetic place - a
// feature present only 9:00-17:00 on weekdays is predicted visible on
// Tuesday 10:00 and not at 02:00 nor on Sunday, a permanent one always, and
// days the place was not observed do not bias the models - plus the
// timelines, the memory bound and the options.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <random>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/temporal/feature_place.h"
#include "evermap/temporal/frame.h"
#include "evermap/temporal/place_feature_frames.h"
#include "evermap/vision/matching.h"
#include "evermap/vision/pinhole_features.h"
#include "feature_scene.h"
#include "test_files.h"

namespace evermap::temporal {
namespace {

using testing::At;
using testing::Presence;
using testing::SceneFeature;

constexpr int kTrainDays = 21;        // three weeks from Monday
constexpr double kStepHours = 1.0 / 3;  // every 20 minutes

struct Scene {
  std::vector<SceneFeature> features;
  std::vector<SceneFeature> permanent, office;
};

Scene MakeScene(uint64_t seed) {
  std::mt19937_64 rng(seed);
  Scene s;
  s.permanent = testing::RandomFeatures(40, Presence::kAlways, rng);
  s.office = testing::RandomFeatures(20, Presence::kOfficeHours, rng);
  s.features = s.permanent;
  s.features.insert(s.features.end(), s.office.begin(), s.office.end());
  return s;
}

// Observes `scene` every 20 minutes for three weeks, skipping the days for
// which `skip_day` is true (the place was not visited: gaps).
FeaturePlace Train(const Scene& scene, uint64_t seed, bool (*skip_day)(int) = nullptr,
                   const FeaturePlaceConfig& config = {}) {
  std::mt19937_64 rng(seed);
  FeaturePlace place({"desk", {}});
  for (int day = 0; day < kTrainDays; ++day) {
    if (skip_day && skip_day(day)) continue;
    for (double h = 0; h < 24 - 1e-9; h += kStepHours) {
      const Ticks t = At(day, h);
      place.AddObservation(t, testing::Observe(scene.features, t, rng), config);
    }
  }
  place.Fit(config.model);
  return place;
}

// The stored feature a scene feature became (closest descriptor), or -1.
int StoredIndex(const FeaturePlace& place, const SceneFeature& f) {
  int best = -1, best_d = 9;
  for (size_t j = 0; j < place.feature_count(); ++j) {
    const int d = vision::HammingDistance(f.descriptor, place.descriptors().BinaryRow(j));
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(j);
    }
  }
  return best;
}

const Scene& TheScene() {
  static const Scene scene = MakeScene(7);
  return scene;
}

const FeaturePlace& TrainedPlace() {
  static const FeaturePlace place = Train(TheScene(), 11);
  return place;
}

double P(const FeaturePlace& place, int feature, Ticks t, int order) {
  return place.Predict(ToUnixSeconds(t), order)[static_cast<size_t>(feature)];
}

// Days 22 (Tuesday after the training) and 27 (Sunday).
const Ticks kTuesday10 = At(22, 10.0);
const Ticks kTuesday02 = At(22, 2.0);
const Ticks kSunday10 = At(27, 10.0);

TEST(FeaturePlace, EveryObservedFeatureIsStoredOnceAndTimelinesHoldOnlyObservations) {
  const FeaturePlace& place = TrainedPlace();
  EXPECT_EQ(place.observation_count(), static_cast<size_t>(kTrainDays * 72));
  std::set<int> stored;
  for (const SceneFeature& f : TheScene().features) {
    const int j = StoredIndex(place, f);
    ASSERT_GE(j, 0);
    EXPECT_TRUE(stored.insert(j).second) << "two scene features share a stored feature";
  }
  // A permanent feature is seen at (nearly) every observation.
  const int p = StoredIndex(place, TheScene().permanent[0]);
  EXPECT_EQ(place.JoinedAt(static_cast<size_t>(p)), 0u);
  EXPECT_GE(place.SeenCount(static_cast<size_t>(p)), place.observation_count() * 95 / 100);
  // An office-hours feature: seen at 10:00 on Monday, not at 02:00.
  const int o = StoredIndex(place, TheScene().office[0]);
  EXPECT_TRUE(place.Seen(static_cast<size_t>(o), 30));   // Monday 10:00 (30th observation)
  EXPECT_FALSE(place.Seen(static_cast<size_t>(o), 6));   // Monday 02:00
}

TEST(FeaturePlace, OfficeHoursFeatureIsPredictedOnWeekdayMorningsOnly) {
  const FeaturePlace& place = TrainedPlace();
  ASSERT_EQ(place.max_order(), 4);
  // Orders 0 (static), 1 (the daily component) and 2 (+ its 12-hour
  // harmonic) cannot tell Sunday from Tuesday; from order 3 (+ a weekly
  // component) the models can.
  for (int order = 3; order <= 4; ++order) {
    for (const SceneFeature& f : TheScene().office) {
      const int j = StoredIndex(place, f);
      ASSERT_GE(j, 0);
      EXPECT_GE(P(place, j, kTuesday10, order), 0.5) << "order " << order;
      EXPECT_LT(P(place, j, kTuesday02, order), 0.5) << "order " << order;
      EXPECT_LT(P(place, j, kSunday10, order), 0.5) << "order " << order;
    }
  }
  for (const SceneFeature& f : TheScene().office) {
    const int j = StoredIndex(place, f);
    EXPECT_GE(P(place, j, kTuesday10, 1), 0.5);
    EXPECT_LT(P(place, j, kTuesday02, 1), 0.5);
    EXPECT_GE(P(place, j, kSunday10, 2), 0.5);  // order 2 still sees every day alike
  }
  // The static model holds the mean visibility: 5/7 * 8/24.
  const int j = StoredIndex(place, TheScene().office[0]);
  EXPECT_NEAR(P(place, j, kTuesday10, 0), 5.0 / 7 * 8 / 24, 0.03);
  EXPECT_LT(P(place, j, kTuesday10, 0), 0.5);
}

TEST(FeaturePlace, PermanentFeatureIsPredictedAlways) {
  const FeaturePlace& place = TrainedPlace();
  for (int order = 0; order <= 4; ++order) {
    for (const SceneFeature& f : TheScene().permanent) {
      const int j = StoredIndex(place, f);
      for (Ticks t : {kTuesday10, kTuesday02, kSunday10, At(100, 23.5)}) {
        EXPECT_GE(P(place, j, t, order), 0.9) << "order " << order;
      }
    }
  }
}

bool SkipSomeDays(int day) { return day == 2 || day == 9 || day == 10 || day == 16 || day == 19; }

TEST(FeaturePlace, GapsDoNotBiasThePrediction) {
  const FeaturePlace gappy = Train(TheScene(), 11, SkipSomeDays);
  const FeaturePlace& full = TrainedPlace();
  EXPECT_EQ(gappy.observation_count(), static_cast<size_t>((kTrainDays - 5) * 72));
  // A permanent feature stays certain: unobserved days are not misses.
  const int pg = StoredIndex(gappy, TheScene().permanent[1]);
  EXPECT_GE(gappy.Model(0).Gain(static_cast<size_t>(pg)), 0.95);
  // The office-hours feature: the same mean visibility and, at orders 0-1,
  // the same prediction all week as without gaps; at the orders that model
  // the week (3, 4) the same states at the test times. (The higher
  // components of a gappy record differ somewhat: the non-uniform transform
  // of fewer days.)
  const int og = StoredIndex(gappy, TheScene().office[1]);
  const int of = StoredIndex(full, TheScene().office[1]);
  EXPECT_NEAR(gappy.Model(0).Gain(static_cast<size_t>(og)), full.Model(0).Gain(static_cast<size_t>(of)), 0.02);
  for (int order = 0; order <= 1; ++order) {
    for (double hour = 0; hour < 24 * 7; hour += 1.5) {
      const Ticks t = At(21, hour);
      EXPECT_NEAR(P(gappy, og, t, order), P(full, of, t, order), 0.05) << "order " << order << " hour " << hour;
    }
  }
  for (int order = 3; order <= 4; ++order) {
    EXPECT_GE(P(gappy, og, kTuesday10, order), 0.5) << "order " << order;
    EXPECT_LT(P(gappy, og, kTuesday02, order), 0.5) << "order " << order;
    EXPECT_LT(P(gappy, og, kSunday10, order), 0.5) << "order " << order;
  }
}

TEST(FeaturePlace, PredictedSetsFollowTheRule) {
  const FeaturePlace& place = TrainedPlace();
  FeaturePredictionOptions threshold;
  threshold.rule = PredictionRule::kThreshold;
  const auto day = place.PredictedSet(ToUnixSeconds(kTuesday10), 4, threshold);
  const auto night = place.PredictedSet(ToUnixSeconds(kTuesday02), 4, threshold);
  EXPECT_GE(day.size(), 60u);
  EXPECT_GE(night.size(), 40u);
  EXPECT_LT(night.size(), 50u);
  for (const SceneFeature& f : TheScene().office) {
    const uint32_t j = static_cast<uint32_t>(StoredIndex(place, f));
    EXPECT_TRUE(std::binary_search(day.begin(), day.end(), j));
    EXPECT_FALSE(std::binary_search(night.begin(), night.end(), j));
  }
  FeaturePredictionOptions top;
  top.rule = PredictionRule::kTopK;
  top.top_k = 10;
  const auto best = place.PredictedSet(ToUnixSeconds(kTuesday02), 4, top);
  ASSERT_EQ(best.size(), 10u);
  const std::vector<float> p = place.Predict(ToUnixSeconds(kTuesday02), 4);
  for (size_t i = 1; i < best.size(); ++i) EXPECT_GE(p[best[i - 1]], p[best[i]]);
  EXPECT_THROW((void)place.Predict(0.0, 5), UsageError);
  EXPECT_THROW((void)place.Predict(0.0, -1), UsageError);
}

TEST(FeaturePlace, ALateFeatureWasAbsentBeforeItJoined) {
  std::mt19937_64 rng(3);
  const std::vector<SceneFeature> base = testing::RandomFeatures(30, Presence::kAlways, rng);
  std::vector<SceneFeature> later = base;
  const std::vector<SceneFeature> extra = testing::RandomFeatures(15, Presence::kAlways, rng);
  later.insert(later.end(), extra.begin(), extra.end());
  for (bool absent : {true, false}) {
    FeaturePlaceConfig config;
    config.model.absent_before_joining = absent;
    FeaturePlace place({"p", {}});
    std::mt19937_64 obs(5);
    for (int i = 0; i < 300; ++i) {
      const Ticks t = At(0, i * 0.5);
      place.AddObservation(t, testing::Observe(i < 200 ? base : later, t, obs), config);
    }
    place.Fit(config.model);
    const int j = StoredIndex(place, extra[0]);
    ASSERT_GE(j, 0);
    EXPECT_EQ(place.JoinedAt(static_cast<size_t>(j)), 200u);
    const double gain = place.Model(0).Gain(static_cast<size_t>(j));
    if (absent) {
      EXPECT_NEAR(gain, 100.0 / 300, 0.02);
    } else {
      EXPECT_GE(gain, 0.95);
    }
  }
}

TEST(FeaturePlace, MemoryStaysBounded) {
  const FeaturePlace& place = TrainedPlace();
  // Clutter (2 new features per observation, never seen again) is pruned
  // two days after it joined: what remains is the scene plus two days of it.
  EXPECT_LE(place.feature_count(), 60u + 2 * 72 * 2 + 2);
  const Ticks last = place.observation_times().back();
  for (size_t j = 0; j < place.feature_count(); ++j) {
    if (place.SeenCount(j) == 1) {
      EXPECT_LE(TicksToSeconds(last - place.observation_times()[place.JoinedAt(j)]), 2 * 86400.0 + 1);
    }
  }
  const FeaturePlaceMemory m = place.Memory();
  EXPECT_EQ(m.features, place.feature_count());
  EXPECT_GT(m.timeline_bytes, place.feature_count() * 8);
  EXPECT_GT(m.model_bytes, 0u);
  EXPECT_EQ(m.total(), m.timeline_bytes + m.feature_bytes + m.model_bytes);

  // The cap: never more than max_features, and the most-seen survive.
  FeaturePlaceConfig config;
  config.model.max_features = 50;
  std::mt19937_64 rng(9);
  FeaturePlace capped({"c", {}});
  for (int i = 0; i < 72 * 4; ++i) {
    const Ticks t = At(0, i * kStepHours);
    capped.AddObservation(t, testing::Observe(TheScene().features, t, rng), config);
    ASSERT_LE(capped.feature_count(), 50u);
  }
  for (const SceneFeature& f : TheScene().permanent) EXPECT_GE(StoredIndex(capped, f), 0);
}

TEST(FeaturePlace, RejectsBadObservations) {
  FeaturePlace place({"p", {}});
  std::mt19937_64 rng(1);
  const FeaturePlaceConfig config;
  const vision::FeatureSet v = testing::Observe(TheScene().features, At(0, 1), rng);
  place.AddObservation(At(0, 1), v, config);
  try {
    place.AddObservation(At(0, 1), v, config);
    ADD_FAILURE() << "repeated time accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("\"p\""), std::string::npos) << e.what();
  }
  vision::FeatureSet broken = v;
  broken.pixels.pop_back();
  EXPECT_THROW(place.AddObservation(At(0, 2), broken, config), DataError);
  vision::FeatureSet other;
  other.descriptors = vision::DescriptorMatrix(vision::DescriptorKind::kBinary, 61);
  other.bearings.push_back(Eigen::Vector3d::UnitX());
  other.pixels.push_back({});
  other.descriptors.AppendBinary(std::vector<uint8_t>(61, 0));
  EXPECT_THROW(place.AddObservation(At(0, 3), other, config), DataError);
  EXPECT_EQ(place.observation_count(), 1u);
  EXPECT_THROW((void)place.Predict(0.0, 0), UsageError);  // not fitted
}

TEST(FeaturePlace, BuildingIsDeterministic) {
  const FeaturePlace a = Train(TheScene(), 11, SkipSomeDays);
  const FeaturePlace b = Train(TheScene(), 11, SkipSomeDays);
  ASSERT_EQ(a.feature_count(), b.feature_count());
  EXPECT_EQ(a.descriptors(), b.descriptors());
  EXPECT_EQ(a.Predict(ToUnixSeconds(kTuesday10), 3), b.Predict(ToUnixSeconds(kTuesday10), 3));
}

TEST(FeaturePlaceOptions, ShippedIniLoadsStrictly) {
  const auto ini = config::IniFile::Load((evermap::testing::SourceDir() / "ini/places_features.ini").string());
  const FeaturePlaceConfig c = FeaturePlaceConfig::FromIni(ini);
  const auto frames_section = ini.OptionalSection("places_frames");
  ASSERT_TRUE(frames_section.has_value());
  const auto frames = config::LoadOptions<ImageFrameOptions>(*frames_section);
  EXPECT_NO_THROW(ini.ExpectAllConsumed());
  EXPECT_FALSE(c.Validate().has_value());
  // The shipped file states the code's defaults.
  const ImageFrameOptions frame_defaults;
  EXPECT_EQ(frames.image_label, frame_defaults.image_label);
  EXPECT_EQ(frames.sensor, frame_defaults.sensor);
  EXPECT_DOUBLE_EQ(frames.place_radius_m, frame_defaults.place_radius_m);
  const FeaturePlaceConfig d;
  EXPECT_EQ(c.model.max_order, d.model.max_order);
  EXPECT_EQ(c.model.max_features, d.model.max_features);
  EXPECT_DOUBLE_EQ(c.model.merge_angle_rad, d.model.merge_angle_rad);
  EXPECT_EQ(c.prediction.rule, d.prediction.rule);
  EXPECT_EQ(c.prediction.top_k, d.prediction.top_k);
  EXPECT_DOUBLE_EQ(c.prediction.threshold, d.prediction.threshold);
  EXPECT_EQ(c.image_features.max_features, d.image_features.max_features);
}

TEST(FeaturePlaceOptions, StrictReadingAndValidation) {
  auto load = [](const std::string& text) {
    const auto ini = config::IniFile::FromString(text, "pf.ini");
    const FeaturePlaceConfig c = FeaturePlaceConfig::FromIni(ini);
    ini.ExpectAllConsumed();
    return c;
  };
  EXPECT_EQ(load("[places_prediction]\nrule = top_k\ntop_k = 50\n").prediction.rule, PredictionRule::kTopK);
  for (const char* bad : {"[places_prediction]\nrule = best\n", "[places_prediction]\nthreshold = 0\n",
                          "[places_prediction]\nthreshold = 12xyz\n", "[places_model]\nmax_order = 17\n",
                          "[places_model]\nmax_features = 0\n", "[places_model]\nharmonics = 1e400\n",
                          "[places_model]\nmerge_angle_deg = abc\n", "[places_model]\nunknown = 1\n",
                          "[places_matching]\nratio = 2\n"}) {
    try {
      (void)load(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("pf.ini"), std::string::npos) << e.what();
    }
  }
  FeaturePlaceOptions o;
  o.max_order = -1;
  EXPECT_TRUE(o.Validate().has_value());
  FeaturePredictionOptions p;
  p.top_k = 0;
  EXPECT_TRUE(p.Validate().has_value());
}

}  // namespace
}  // namespace evermap::temporal

namespace evermap::temporal {
namespace {

// The pinhole support the places' default camera uses (vision/pinhole_*.h).
TEST(FeaturePlacePinhole, BearingsRoundTripAndImageFeaturesAreUpright) {
  const vision::PinholeIntrinsics k = testing::TestCamera();
  EXPECT_FALSE(k.Validate().has_value());
  for (const vision::Pixel p : {vision::Pixel{0, 0}, vision::Pixel{159.5, 119.5}, vision::Pixel{300.25, 17.5}}) {
    const Eigen::Vector3d b = k.PixelToBearing(p);
    EXPECT_NEAR(b.norm(), 1.0, 1e-12);
    const vision::Pixel q = k.BearingToPixel(b).value();
    EXPECT_NEAR(q.u, p.u, 1e-9);
    EXPECT_NEAR(q.v, p.v, 1e-9);
  }
  EXPECT_GT(k.PixelToBearing({0, 119.5}).y(), 0.0);  // left of the image is +y
  EXPECT_GT(k.PixelToBearing({159.5, 0}).z(), 0.0);  // top is +z
  EXPECT_FALSE(k.BearingToPixel(-Eigen::Vector3d::UnitX()).has_value());

  // A seeded random-block texture: features, and the same ones after a shift.
  std::mt19937_64 rng(12);
  std::uniform_int_distribution<int> grey(0, 255);
  std::vector<uint8_t> image(320 * 240), shifted(320 * 240, 0);
  std::vector<uint8_t> blocks(40 * 30);
  for (uint8_t& b : blocks) b = static_cast<uint8_t>(grey(rng));
  for (int v = 0; v < 240; ++v) {
    for (int u = 0; u < 320; ++u) image[static_cast<size_t>(v * 320 + u)] = blocks[static_cast<size_t>(v / 8 * 40 + u / 8)];
  }
  for (int v = 0; v < 240; ++v) {
    for (int u = 5; u < 320; ++u) shifted[static_cast<size_t>(v * 320 + u)] = image[static_cast<size_t>(v * 320 + u - 5)];
  }
  vision::PinholeFeatureExtractor extractor({}, k);
  const vision::FeatureSet a = extractor.Extract(vision::ImageView::Gray(image.data(), 320, 240));
  const vision::FeatureSet b = extractor.Extract(vision::ImageView::Gray(shifted.data(), 320, 240));
  EXPECT_FALSE(a.Check().has_value());
  EXPECT_GE(a.size(), 200u);
  EXPECT_LE(a.size(), 500u);
  const std::vector<vision::Match> m = vision::MatchDescriptors(b.descriptors, a.descriptors, {});
  ASSERT_GE(m.size(), 100u);
  int shifted_by_5 = 0;
  for (const vision::Match& x : m) {
    if (std::abs(b.pixels[x.query].u - a.pixels[x.train].u - 5.0) < 1.5) ++shifted_by_5;
  }
  EXPECT_GE(shifted_by_5, static_cast<int>(m.size()) * 9 / 10);
  EXPECT_THROW((void)extractor.Extract(vision::ImageView::Gray(image.data(), 160, 240)), DataError);
}

}  // namespace
}  // namespace evermap::temporal
