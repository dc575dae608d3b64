// The desired heading of eq. 1-2 as a weighted circular mean, its refusals
// and the bounded hold of the last heading.
#include "evermap/navigation/visual_heading.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "evermap/core/angles.h"
#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "error_messages.h"

namespace evermap::navigation {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(VisualHeading, WeightsFollowTheSimilarities) {
  const auto e = CombineHeadings(NodeHeading{10 * kDeg, 300}, NodeHeading{40 * kDeg, 100});
  ASSERT_TRUE(e.has_value());
  EXPECT_DOUBLE_EQ(e->weight_current, 0.75);
  EXPECT_DOUBLE_EQ(e->weight_next, 0.25);
  // atan2(0.75 sin 10 + 0.25 sin 40, 0.75 cos 10 + 0.25 cos 40).
  EXPECT_NEAR(e->theta_rad, std::atan2(0.75 * std::sin(10 * kDeg) + 0.25 * std::sin(40 * kDeg),
                                       0.75 * std::cos(10 * kDeg) + 0.25 * std::cos(40 * kDeg)),
              1e-12);
  // 30 deg apart, the circular mean is 0.13 deg from the paper's weighted sum
  // (17.37 vs 17.50 deg); both lean to the better-matched node.
  EXPECT_NEAR(e->theta_rad, 0.75 * 10 * kDeg + 0.25 * 40 * kDeg, 0.2 * kDeg);
  EXPECT_LT(e->theta_rad, 25 * kDeg);
}

TEST(VisualHeading, MatchesTheWeightedSumForCloseAnglesAtRandom) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> angle(-170 * kDeg, 170 * kDeg), spread(-5 * kDeg, 5 * kDeg),
      sim(1, 500);
  for (int i = 0; i < 1000; ++i) {
    const double a = angle(rng), b = a + spread(rng), sa = sim(rng), sb = sim(rng);
    const auto e = CombineHeadings(NodeHeading{a, sa}, NodeHeading{b, sb});
    ASSERT_TRUE(e.has_value());
    const double sum = (sa * a + sb * b) / (sa + sb);
    EXPECT_NEAR(WrapToPi(e->theta_rad - sum), 0.0, 0.01 * kDeg) << a << " " << b;
  }
}

TEST(VisualHeading, WrapAroundIsSafe) {
  // -179 and 179 deg: the raw weighted sum says 0, the right answer is 180.
  const auto e = CombineHeadings(NodeHeading{-179 * kDeg, 100}, NodeHeading{179 * kDeg, 100});
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(std::abs(e->theta_rad), std::numbers::pi, 1e-9);
  const auto f = CombineHeadings(NodeHeading{-170 * kDeg, 300}, NodeHeading{170 * kDeg, 100});
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(f->theta_rad, -175 * kDeg, 0.05 * kDeg);
}

TEST(VisualHeading, ARefusedNodeLeavesTheOther) {
  auto e = CombineHeadings(std::nullopt, NodeHeading{25 * kDeg, 80});
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(e->theta_rad, 25 * kDeg, 1e-12);
  EXPECT_EQ(e->weight_current, 0.0);
  EXPECT_EQ(e->weight_next, 1.0);
  e = CombineHeadings(NodeHeading{-60 * kDeg, 5}, NodeHeading{30 * kDeg, 0});  // S = 0 is no vote
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(e->theta_rad, -60 * kDeg, 1e-12);
  EXPECT_FALSE(CombineHeadings(std::nullopt, std::nullopt).has_value());
  EXPECT_FALSE(CombineHeadings(NodeHeading{0, 0}, NodeHeading{1, 0}).has_value());
  EXPECT_THROW(CombineHeadings(NodeHeading{0, -1}, std::nullopt), std::invalid_argument);
  EXPECT_THROW(CombineHeadings(NodeHeading{NAN, 10}, std::nullopt), std::invalid_argument);
}

TEST(VisualHeading, OppositeVotesOfEqualWeightAreDeterministic) {
  const auto e = CombineHeadings(NodeHeading{90 * kDeg, 50}, NodeHeading{-90 * kDeg, 50});
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(e->theta_rad, 90 * kDeg, 1e-12);
}

TEST(HeadingFilter, HoldsTheLastHeadingForABoundedTimeThenStops) {
  HeadingFilter filter(HeadingOptions{2.0});
  EXPECT_EQ(filter.Update(0.0, std::nullopt, std::nullopt).status, HeadingStatus::kStop);  // never a heading
  HeadingDecision d = filter.Update(1.0, NodeHeading{20 * kDeg, 100}, NodeHeading{30 * kDeg, 100});
  EXPECT_EQ(d.status, HeadingStatus::kBoth);
  EXPECT_NEAR(d.theta_rad, 25 * kDeg, 1e-9);
  d = filter.Update(1.5, std::nullopt, NodeHeading{40 * kDeg, 10});
  EXPECT_EQ(d.status, HeadingStatus::kOneNode);
  EXPECT_NEAR(d.theta_rad, 40 * kDeg, 1e-12);
  d = filter.Update(3.5, std::nullopt, std::nullopt);  // 2.0 s after the last vote
  EXPECT_EQ(d.status, HeadingStatus::kHolding);
  EXPECT_NEAR(d.theta_rad, 40 * kDeg, 1e-12);
  EXPECT_EQ(filter.Update(3.51, std::nullopt, std::nullopt).status, HeadingStatus::kStop);
  d = filter.Update(4.0, NodeHeading{-5 * kDeg, 3}, std::nullopt);  // a vote again
  EXPECT_EQ(d.status, HeadingStatus::kOneNode);
  filter.Reset();
  EXPECT_EQ(filter.Update(4.1, std::nullopt, std::nullopt).status, HeadingStatus::kStop);
  EXPECT_STREQ(HeadingStatusName(HeadingStatus::kHolding), "holding");
}

TEST(HeadingFilter, OptionsAreReadAndValidated) {
  const auto ini = config::IniFile::FromString("[navigation_heading]\nmax_hold_s = 3.5\n", "nav.ini");
  EXPECT_EQ(config::LoadOptions<HeadingOptions>(ini.Section("navigation_heading")).max_hold_s, 3.5);
  const auto bad = config::IniFile::FromString("[navigation_heading]\nmax_hold_s = -1\n", "nav.ini");
  EXPECT_NE(testing::ConfigErrorOf([&] { config::LoadOptions<HeadingOptions>(bad.Section("navigation_heading")); })
                .find("nav.ini [navigation_heading] max_hold_s"),
            std::string::npos);
  EXPECT_THROW((HeadingFilter(HeadingOptions{-1.0})), ConfigError);
}

}  // namespace
}  // namespace evermap::navigation
