// ini/navigation.ini and the navigation options (navigation_config.h): the
// shipped file loads strictly and states exactly the built-in defaults; bad
// files are refused with the file, section and key named.
#include <gtest/gtest.h>

#include <fstream>

#include "error_messages.h"
#include "evermap/core/error.h"
#include "evermap/navigation/navigation_config.h"
#include "ptg_ini_text.h"
#include "test_files.h"

namespace evermap::navigation {
namespace {

std::string Shipped() { return (evermap::testing::SourceDir() / "ini/navigation.ini").string(); }

// Every member of `T` listed, compared between `a` and `b` (angles are
// converted from degrees, so equal within 1e-15).
template <class T>
void ExpectSameDoubles(const T& a, const T& b, std::initializer_list<double T::*> members) {
  int i = 0;
  for (double T::*m : members) EXPECT_NEAR(a.*m, b.*m, 1e-15) << "member " << i++;
}

TEST(NavigationConfig, ShippedIniStatesTheDefaults) {
  const NavigationConfig c = NavigationConfig::Load(Shipped());
  const NavigationConfig d;
  EXPECT_EQ(c.navigator.avoid, d.navigator.avoid);
  ExpectSameDoubles(c.navigator, d.navigator,
                    {&NavigatorOptions::speed_mps, &NavigatorOptions::goal_speed_mps,
                     &NavigatorOptions::control_period_s, &NavigatorOptions::max_run_s});
  EXPECT_EQ(c.guide.min_similarity, d.guide.min_similarity);
  EXPECT_EQ(c.guide.pass_confirmations, d.guide.pass_confirmations);
  EXPECT_EQ(c.guide.seed, d.guide.seed);
  ExpectSameDoubles(c.guide, d.guide,
                    {&RouteGuideOptions::lateral_gain, &RouteGuideOptions::goal_lateral_gain,
                     &RouteGuideOptions::max_correction_rad, &RouteGuideOptions::pass_min_fraction,
                     &RouteGuideOptions::pass_max_fraction, &RouteGuideOptions::localise_timeout_s});
  EXPECT_EQ(c.heading.max_hold_s, d.heading.max_hold_s);
  using P = PaperAvoidanceOptions;
  EXPECT_EQ(c.paper.max_recursion, d.paper.max_recursion);
  ExpectSameDoubles(c.paper, d.paper,
                    {&P::heading_gain, &P::max_turn_rate_rad_s, &P::turn_threshold_rad, &P::front_half_angle_rad,
                     &P::side_half_angle_rad, &P::front_clearance_m, &P::side_clearance_m, &P::rear_clearance_m,
                     &P::escape_turn_rad, &P::escape_forward_m, &P::back_up_m, &P::free_turn_rad, &P::free_forward_m,
                     &P::manoeuvre_speed_mps, &P::manoeuvre_turn_rate_rad_s, &P::manoeuvre_gain,
                     &P::turn_tolerance_rad, &P::move_tolerance_m, &P::manoeuvre_timeout_s});
  EXPECT_EQ(c.ptg.mrpt, d.ptg.mrpt);
  EXPECT_EQ(c.ptg.target_distance_m, d.ptg.target_distance_m);
  EXPECT_EQ(c.ptg.holonomic_method, d.ptg.holonomic_method);
}

TEST(NavigationConfig, NoFileMeansTheDefaults) {
  const NavigationConfig c = NavigationConfig::Load("");
  EXPECT_EQ(c.navigator.avoid, AvoidStrategy::kPaper);
  EXPECT_EQ(c.guide.lateral_gain, RouteGuideOptions{}.lateral_gain);
}

std::string LoadError(const std::string& text) {
  const evermap::testing::TempDir dir;
  const auto path = dir / "nav.ini";
  std::ofstream(path) << text;
  return evermap::testing::ConfigErrorOf([&] { NavigationConfig::Load(path.string()); });
}

TEST(NavigationConfig, BadFilesNameSectionAndKey) {
  const std::string unknown_key = LoadError("[navigation_route]\nlateral_gian = 0.2\n");
  EXPECT_NE(unknown_key.find("lateral_gian"), std::string::npos) << unknown_key;
  const std::string unknown_section = LoadError("[navigation_rout]\nlateral_gain = 0.2\n");
  EXPECT_NE(unknown_section.find("navigation_rout"), std::string::npos) << unknown_section;
  const std::string range = LoadError("[navigation_route]\nlateral_gain = 1.5\n");
  EXPECT_NE(range.find("[navigation_route] lateral_gain"), std::string::npos) << range;
  const std::string choice = LoadError("[navigation]\navoid = bug2\n");
  EXPECT_NE(choice.find("avoid"), std::string::npos) << choice;
  EXPECT_NE(choice.find("paper"), std::string::npos) << choice;
  const std::string ptg = LoadError("[navigation_ptg]\ntarget_distanse_m = 1\n");
  EXPECT_NE(ptg.find("target_distanse_m"), std::string::npos) << ptg;
  // A MRPT section written in the file replaces the built-in one: MRPT's own
  // loader then names what is missing.
  const std::string mrpt = LoadError("[CHolonomicND]\nTOO_CLOSE_OBSTACLE = 0.1\n");
  EXPECT_NE(mrpt.find("CHolonomicND"), std::string::npos) << mrpt;
}

TEST(NavigationConfig, AvoidStrategyNames) {
  EXPECT_EQ(ParseAvoidStrategy("paper"), AvoidStrategy::kPaper);
  EXPECT_EQ(ParseAvoidStrategy("ptg"), AvoidStrategy::kPtg);
  EXPECT_EQ(ParseAvoidStrategy("PTG"), std::nullopt);
  EXPECT_STREQ(AvoidStrategyName(AvoidStrategy::kPtg), "ptg");
}

}  // namespace
}  // namespace evermap::navigation
