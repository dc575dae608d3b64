// Options of the map pipelines: defaults, strict reading, validation, and
// the shipped ini/map.ini.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/map/daily_update.h"
#include "evermap/map/map_options.h"
#include "evermap/vision/equirect_camera.h"
#include "evermap/vision/features.h"
#include "test_files.h"

namespace evermap::map {
namespace {

TEST(MapOptions, DefaultsAreValid) {
  EXPECT_FALSE(TeachOptions{}.Validate());
  EXPECT_FALSE(UpdateOptions{}.Validate());
  EXPECT_FALSE(LocaliseOptions{}.Validate());
}

// The angle keys are declared once (degrees in the file, radians in the
// struct): an absent key leaves the struct's radians exactly, and Validate
// reports the radian member against the degree range in radians.
TEST(MapOptions, AngleDefaultsComeFromTheStruct) {
  const config::IniFile ini =
      config::IniFile::FromString("[map_teach]\n[map_update]\n", "test.ini");
  const PipelineOptions o = PipelineOptionsFromIni(ini);
  const TeachOptions teach;
  EXPECT_EQ(o.teach.odometry_min_rot_std_rad, teach.odometry_min_rot_std_rad);
  EXPECT_EQ(o.teach.visual_yaw_std_rad, teach.visual_yaw_std_rad);
  EXPECT_EQ(o.teach.visual_direction_std_rad, teach.visual_direction_std_rad);
  EXPECT_EQ(o.update.match_inlier_threshold_rad, UpdateOptions{}.match_inlier_threshold_rad);
  // ... and they are the degrees the comments state.
  const config::IniFile explicit_ini = config::IniFile::FromString(
      "[map_teach]\nodometry_min_rot_std_deg = 0.5\nvisual_yaw_std_deg = 2\n"
      "visual_direction_std_deg = 10\n[map_update]\nmatch_inlier_threshold_deg = 1.5\n",
      "test.ini");
  const PipelineOptions e = PipelineOptionsFromIni(explicit_ini);
  EXPECT_EQ(e.teach.odometry_min_rot_std_rad, teach.odometry_min_rot_std_rad);
  EXPECT_EQ(e.teach.visual_yaw_std_rad, teach.visual_yaw_std_rad);
  EXPECT_EQ(e.teach.visual_direction_std_rad, teach.visual_direction_std_rad);
  EXPECT_EQ(e.update.match_inlier_threshold_rad, UpdateOptions{}.match_inlier_threshold_rad);
}

TEST(MapOptions, ValidateNamesFieldValueAndRule) {
  TeachOptions teach;
  teach.visual_yaw_std_rad = 2.0;
  EXPECT_EQ(teach.Validate(), "visual_yaw_std_rad = 2: must be a number in (0, 1.5707963267948966]");
  teach = TeachOptions{};
  teach.min_node_gap_m = 3.0;
  EXPECT_EQ(teach.Validate(), "min_node_gap_m = 3: must be <= node_spacing_m");
  UpdateOptions update;
  update.day_boundary_h = 24.0;
  EXPECT_EQ(update.Validate(), "day_boundary_h = 24: must be a number in [0, 24)");
  LocaliseOptions localise;
  localise.shortlist_size = 0;
  EXPECT_EQ(localise.Validate(), "shortlist_size = 0: must be a number in [1, 1e+05]");
  // Through the file: the reader's message, in the file's unit.
  try {
    PipelineOptionsFromIni(
        config::IniFile::FromString("[map_teach]\nvisual_yaw_std_deg = 91\n", "bad.ini"));
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "bad.ini [map_teach] visual_yaw_std_deg = \"91\": expected an angle (degrees) in "
              "(0, 90]");
  }
}

TEST(MapOptions, ReadsEveryKey) {
  const config::IniFile ini = config::IniFile::FromString(
      "[map_teach]\nnode_spacing_m = 1.5\nsimilarity_drop_min = 20\nvisual_yaw_std_deg = "
      "4\noptimise = false\n"
      "[map_update]\nday_boundary_h = 3\nmin_matches = 12\nmatch_inlier_threshold_deg = 2\nviews_per_node = 2\n"
      "history_days = 30\n"
      "[map_localise]\nmode = static\nshortlist_size = 5\nseed = 9\n"
      "[memory]\nstm_stages = 2\n",
      "test.ini");
  const PipelineOptions o = PipelineOptionsFromIni(ini);
  EXPECT_DOUBLE_EQ(o.teach.node_spacing_m, 1.5);
  EXPECT_EQ(o.teach.similarity_drop_min, 20);
  EXPECT_NEAR(o.teach.visual_yaw_std_rad, 4.0 * M_PI / 180.0, 1e-12);
  EXPECT_FALSE(o.teach.optimise);
  EXPECT_DOUBLE_EQ(o.update.day_boundary_h, 3.0);
  EXPECT_EQ(o.update.min_matches, 12);
  EXPECT_EQ(o.update.views_per_node, 2);
  EXPECT_EQ(o.update.history_days, 30);
  EXPECT_EQ(o.localise.mode, ViewMode::kStatic);
  EXPECT_EQ(o.localise.shortlist_size, 5);
  EXPECT_EQ(o.localise.seed, 9u);
  EXPECT_EQ(o.memory.stm_stages, 2);
  EXPECT_NO_THROW(ini.ExpectAllConsumed());
}

TEST(MapOptions, BadValuesNameTheKey) {
  auto message = [](const std::string& text) {
    try {
      PipelineOptionsFromIni(config::IniFile::FromString(text, "bad.ini"));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("[map_teach]\nnode_spacing_m = 12xyz\n").find("node_spacing_m"),
            std::string::npos);
  EXPECT_NE(message("[map_update]\nday_boundary_h = 24\n").find("day_boundary_h"),
            std::string::npos);
  EXPECT_NE(message("[map_localise]\nmode = dynamic\n").find("mode"), std::string::npos);
  EXPECT_NE(message("[map_update]\nviews_per_node = 0\n").find("views_per_node"), std::string::npos);
  EXPECT_NE(message("[map_update]\nhistory_days = 0\n").find("history_days"), std::string::npos);
  EXPECT_NE(message("[map_update]\nhistory_days = 100001\n").find("history_days"), std::string::npos);
  EXPECT_NE(message("[map_teach]\nnode_spacing_m = 1\nmin_node_gap_m = 2\n").find("min_node_gap_m"),
            std::string::npos);
}

TEST(MapOptions, ShippedIniLoadsCompletely) {
  const config::IniFile ini =
      config::IniFile::Load((evermap::testing::SourceDir() / "ini" / "map.ini").string());
  const PipelineOptions o = PipelineOptionsFromIni(ini);
  EXPECT_DOUBLE_EQ(o.teach.node_spacing_m, TeachOptions{}.node_spacing_m);
  EXPECT_EQ(o.update.views_per_node, UpdateOptions{}.views_per_node);
  EXPECT_EQ(o.update.history_days, UpdateOptions{}.history_days);
  EXPECT_EQ(o.localise.mode, ViewMode::kAdaptive);
  EXPECT_EQ(o.optimiser.loss, GraphLoss::kCauchy);
  // The vision sections the map commands read beside them (app/map_input.cpp).
  const vision::EquirectCamera camera =
      vision::EquirectCamera::FromConfig(ini.Section("vision_camera"));
  EXPECT_EQ(camera.width(), 1024);
  config::LoadOptions<vision::FeatureOptions>(ini.Section("vision_features"));
  EXPECT_NO_THROW(ini.ExpectAllConsumed());
}

TEST(DayNumber, UsesTheBoundary) {
  const Ticks t = ParseIsoUtc("2026-11-03T03:59");
  EXPECT_EQ(DayNumber(t, 4.0) + 1, DayNumber(ParseIsoUtc("2026-11-03T04:00"), 4.0));
  EXPECT_EQ(DayNumber(ParseIsoUtc("2026-11-03T04:00"), 4.0),
            DayNumber(ParseIsoUtc("2026-11-04T03:59"), 4.0));
  EXPECT_EQ(DayNumber(t, 0.0), DayNumber(ParseIsoUtc("2026-11-03T23:59"), 0.0));
  EXPECT_EQ(DayNumber(0, 0.0), 0);
  EXPECT_EQ(DayNumber(-1, 0.0), -1);
}

}  // namespace
}  // namespace evermap::map
