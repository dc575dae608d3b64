// The per-place scores of occupancy localisation (place_score.h), on cells
// with known predictions and observations.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/temporal/place_score.h"
#include "evermap/temporal/temporal_options.h"

namespace evermap::temporal {
namespace {

TEST(PlaceScore, HammingCountsCellsOnTheWrongSideOfTheThreshold) {
  const std::vector<float> p = {0.9f, 0.2f, 0.5f, 0.49f, 0.0f};
  const std::vector<uint8_t> o = {1, 1, 0, 0, 0};
  // 0.2 observed occupied and 0.5 (predicted occupied: p >= 0.5) observed free.
  EXPECT_EQ(HammingMismatches(p, o, 0.5), 2u);
  EXPECT_EQ(HammingMismatches(p, o, 0.1), 2u);  // 0.2 now agrees, 0.49 predicts occupied
}

TEST(PlaceScore, LogLikelihoodRatioHasTheClosedForm) {
  const double f = 0.05;
  const std::vector<float> p = {1.0f, 0.0f, 0.5f, 0.8f, 0.8f};
  const std::vector<uint8_t> o = {1, 1, 0, 1, 0};
  const double expected = std::log(0.95 / 0.5) + std::log(0.05 / 0.5) + 0.0 + std::log(0.8 / 0.5) +
                          std::log(0.2 / 0.5);
  EXPECT_NEAR(LogLikelihoodRatio(p, o, f), expected, 1e-6);  // p is float
  // Cells the place never observed are not in the spans: an empty set is no evidence.
  EXPECT_EQ(LogLikelihoodRatio({}, {}, f), 0.0);
  // The floor bounds what one wrong cell costs.
  const std::vector<float> sure = {0.0f};
  const std::vector<uint8_t> occ = {1};
  EXPECT_NEAR(LogLikelihoodRatio(sure, occ, 0.01), std::log(0.02), 1e-9);
}

// A door closed at night, seen by a frame: the static map predicts it at the
// week's mean (closed 0.63 of the time), a daily model at 0.95 at night, one
// that misses the night's edge at 0.45. A place whose cells never change
// (a wall, p = 1) explains the same frame too. Hamming counts the 0.45 door
// as a full mismatch; the likelihood gives it a small cost and rewards the
// confident prediction.
TEST(PlaceScore, LikelihoodRewardsConfidentPredictionsAndDiscountsUncertainOnes) {
  const std::vector<uint8_t> observed(50, 1);
  std::vector<float> wall(50, 1.0f), door_static(50, 1.0f), door_daily(50, 1.0f), door_edge(50, 1.0f);
  for (int c = 0; c < 10; ++c) {  // 10 of the 50 cells are the door
    door_static[c] = 0.63f;
    door_daily[c] = 0.95f;
    door_edge[c] = 0.45f;
  }
  const double f = 0.05;
  EXPECT_EQ(HammingMismatches(door_static, observed, 0.5), 0u);
  EXPECT_EQ(HammingMismatches(door_edge, observed, 0.5), 10u);
  const double l_static = LogLikelihoodRatio(door_static, observed, f);
  const double l_daily = LogLikelihoodRatio(door_daily, observed, f);
  const double l_edge = LogLikelihoodRatio(door_edge, observed, f);
  EXPECT_GT(l_daily, l_static);
  EXPECT_GT(l_static, l_edge);
  // An uncertain cell costs less than a tenth of a confident wrong one.
  EXPECT_LT(std::log(0.5 / 0.45), 0.1 * -std::log(2 * f));
  // The frame's 40 other cells still make the edge model better than no knowledge.
  EXPECT_GT(l_edge, 0.0);
  EXPECT_NEAR(LogLikelihoodRatio(wall, observed, f), l_daily, 1e-5);  // 0.95 is the floor's bound
}

// Normalised Hamming lets a place that knows 20 of a frame's cells (all
// agreeing) beat one that explains 200 with one disagreement; the
// likelihood ratio, summed over the cells each place knows, prefers the
// place that explains more of the frame.
TEST(PlaceScore, LikelihoodGainsFromEveryKnownCellHammingNormalisesItAway) {
  const std::vector<float> few(20, 1.0f);
  const std::vector<uint8_t> few_obs(20, 1);
  std::vector<float> many(200, 1.0f);
  std::vector<uint8_t> many_obs(200, 1);
  many_obs[0] = 0;
  EXPECT_LT(HammingMismatches(few, few_obs, 0.5) / 20.0, HammingMismatches(many, many_obs, 0.5) / 200.0);
  EXPECT_GT(LogLikelihoodRatio(many, many_obs, 0.05), LogLikelihoodRatio(few, few_obs, 0.05));
}

TEST(PlaceScore, OptionsReadTheRuleStrictly) {
  const auto ini = config::IniFile::FromString(
      "[temporal_localisation]\nscore = hamming\nlikelihood_floor = 0.01\n", "t.ini");
  const auto o = config::LoadOptions<LocalisationOptions>(ini.Section("temporal_localisation"));
  EXPECT_EQ(o.score, PlaceScoreRule::kHamming);
  EXPECT_DOUBLE_EQ(o.likelihood_floor, 0.01);
  EXPECT_EQ(LocalisationOptions{}.score, PlaceScoreRule::kLogLikelihood);
  for (const char* bad : {"score = hamm\n", "likelihood_floor = 0.5\n", "likelihood_floor = 0\n",
                          "likelihood_floor = 0.1x\n"}) {
    const auto b = config::IniFile::FromString(std::string("[temporal_localisation]\n") + bad, "t.ini");
    EXPECT_THROW(config::LoadOptions<LocalisationOptions>(b.Section("temporal_localisation")), ConfigError) << bad;
  }
}

}  // namespace
}  // namespace evermap::temporal
