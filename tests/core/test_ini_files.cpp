// Every INI file shipped in ini/ loads through the strict reader, and every
// section in it is read and validated by the component that owns it.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/io/rawlog_scan.h"
#include "evermap/map/graph_optimiser.h"
#include "evermap/map/map_options.h"
#include "evermap/memory/memory_options.h"
#include "evermap/navigation/navigation_config.h"
#include "evermap/spectral/nonuniform_model.h"
#include "evermap/sim/recorder.h"
#include "evermap/sim/rig_options.h"
#include "evermap/sim/world.h"
#include "evermap/spectral/uniform_model.h"
#include "evermap/temporal/temporal_map.h"
#include "evermap/temporal/temporal_options.h"
#include "evermap/vision/equirect_camera.h"
#include "evermap/vision/features.h"
#include "evermap/vision/matching.h"
#include "evermap/vision/relative_pose.h"
#include "evermap/vision/view_shortlist.h"
#include "evermap/vision/yaw_histogram.h"
#include "test_files.h"

namespace evermap {
namespace {

using Loader = std::function<void(const config::IniSection&)>;

// Section name -> the options loader that owns it. A new component adds its
// section here when it ships an INI file.
const std::map<std::string, Loader>& Owners() {
  static const std::map<std::string, Loader> owners = {
      {"rawlog_reader",
       [](const config::IniSection& s) { config::LoadOptions<io::RawlogScanOptions>(s); }},
      {"spectral_uniform",
       [](const config::IniSection& s) { config::LoadOptions<spectral::UniformOptions>(s); }},
      {"spectral_nonuniform",
       [](const config::IniSection& s) { config::LoadOptions<spectral::NonUniformOptions>(s); }},
      {"vision_camera", [](const config::IniSection& s) { vision::EquirectCamera::FromConfig(s); }},
      {"vision_features",
       [](const config::IniSection& s) { config::LoadOptions<vision::FeatureOptions>(s); }},
      {"vision_matching",
       [](const config::IniSection& s) { config::LoadOptions<vision::MatchOptions>(s); }},
      {"vision_yaw_histogram",
       [](const config::IniSection& s) { config::LoadOptions<vision::YawHistogramOptions>(s); }},
      {"sim_robot", [](const config::IniSection& s) { config::LoadOptions<sim::RobotOptions>(s); }},
      {"sim_odometry",
       [](const config::IniSection& s) { config::LoadOptions<sim::OdometryNoiseOptions>(s); }},
      {"sim_panorama", [](const config::IniSection& s) { config::LoadOptions<sim::PanoramaOptions>(s); }},
      {"sim_rgbd", [](const config::IniSection& s) { config::LoadOptions<sim::RgbdOptions>(s); }},
      {"sim_sonar", [](const config::IniSection& s) { config::LoadOptions<sim::SonarOptions>(s); }},
      {"sim_laser", [](const config::IniSection& s) { config::LoadOptions<sim::LaserOptions>(s); }},
      {"sim_record", [](const config::IniSection& s) { config::LoadOptions<sim::RecordOptions>(s); }},
      {"vision_shortlist",
       [](const config::IniSection& s) { config::LoadOptions<vision::ShortlistOptions>(s); }},
      {"vision_relative_pose",
       [](const config::IniSection& s) { config::LoadOptions<vision::RelativePoseOptions>(s); }},
      {"memory", [](const config::IniSection& s) { config::LoadOptions<memory::MemoryOptions>(s); }},
      {"map_teach", [](const config::IniSection& s) { config::LoadOptions<map::TeachOptions>(s); }},
      {"map_update", [](const config::IniSection& s) { config::LoadOptions<map::UpdateOptions>(s); }},
      {"map_localise",
       [](const config::IniSection& s) { config::LoadOptions<map::LocaliseOptions>(s); }},
      {"map_graph_optimiser",
       [](const config::IniSection& s) { config::LoadOptions<map::GraphOptimiserOptions>(s); }},
      {"temporal_octree",
       [](const config::IniSection& s) { config::LoadOptions<temporal::OctreeOptions>(s); }},
      {"temporal_registration",
       [](const config::IniSection& s) { config::LoadOptions<temporal::RegistrationOptions>(s); }},
      {"temporal_localisation",
       [](const config::IniSection& s) { config::LoadOptions<temporal::LocalisationOptions>(s); }},
  };
  return owners;
}

std::vector<std::filesystem::path> ShippedIniFiles() {
  std::vector<std::filesystem::path> files;
  for (const auto& e :
       std::filesystem::recursive_directory_iterator(evermap::testing::SourceDir() / "ini")) {
    // World files (ini/worlds/) are read whole by sim::World (WorldFilesLoad);
    // places.ini, one section per place, by temporal::LoadPlaces (PlacesFileLoads);
    // navigation.ini, whose MRPT navigator sections only the navigator can
    // check, by navigation::NavigationConfig::Load (NavigationFileLoads);
    // places_features.ini, whose sections reuse the vision option structs
    // under places_* names, by temporal::FeaturePlaceConfig::FromIni
    // (FeaturePlaceOptions.ShippedIniLoadsStrictly in tests/temporal);
    // live*.ini, rawlog-grabber files whose sensor sections only MRPT's
    // drivers can check, by `evermap live` (LiveCli.ShippedExampleIniRuns in
    // tests/e2e); sim_robot.ini, the simulator's robot-base plugin section,
    // by sim::SharedRobotOptions (SharedSimulation tests in tests/sim).
    if (e.path().parent_path().filename() == "worlds") continue;
    if (e.path().filename() == "places_features.ini") continue;
    if (e.path().filename().string().rfind("live", 0) == 0) continue;
    if (e.path().filename() == "places.ini") continue;
    if (e.path().filename() == "navigation.ini") continue;
    if (e.path().filename() == "sim_robot.ini") continue;
    if (e.path().extension() == ".ini") files.push_back(e.path());
  }
  return files;
}

TEST(ShippedIni, EveryFileLoadsAndValidates) {
  const auto files = ShippedIniFiles();
  ASSERT_FALSE(files.empty());
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const config::IniFile ini = config::IniFile::Load(path.string());
    ASSERT_FALSE(ini.SectionNames().empty());
    for (const std::string& name : ini.SectionNames()) {
      const auto owner = Owners().find(name);
      ASSERT_NE(owner, Owners().end()) << "no component owns [" << name << "]";
      EXPECT_NO_THROW(owner->second(ini.Section(name)));
    }
    EXPECT_NO_THROW(ini.ExpectAllConsumed());
  }
}

TEST(ShippedIni, WorldFilesLoad) {
  int worlds = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(evermap::testing::SourceDir() / "ini" / "worlds")) {
    if (e.path().extension() != ".ini") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(sim::World::Load(e.path().string()));
    ++worlds;
  }
  EXPECT_GE(worlds, 1);
}

TEST(ShippedIni, PlacesFileLoads) {
  const auto ini = config::IniFile::Load((evermap::testing::SourceDir() / "ini/places.ini").string());
  EXPECT_EQ(temporal::LoadPlaces(ini).size(), 8u);
}

TEST(ShippedIni, NavigationFileLoads) {
  const auto path = (evermap::testing::SourceDir() / "ini/navigation.ini").string();
  EXPECT_NO_THROW(navigation::NavigationConfig::Load(path));
}

TEST(ShippedIni, SimDefaultsMatchTheCode) {
  const auto ini = config::IniFile::Load((evermap::testing::SourceDir() / "ini/sim.ini").string());
  const sim::RigOptions shipped = sim::RigOptions::FromIni(ini);
  const sim::RigOptions defaults;
  EXPECT_EQ(shipped.robot.radius_m, defaults.robot.radius_m);
  EXPECT_DOUBLE_EQ(shipped.robot.max_turn_rate_rad_s, defaults.robot.max_turn_rate_rad_s);
  EXPECT_DOUBLE_EQ(shipped.odometry.rot_std_per_sqrt_m, defaults.odometry.rot_std_per_sqrt_m);
  EXPECT_DOUBLE_EQ(shipped.odometry.rot_std_per_sqrt_rad, defaults.odometry.rot_std_per_sqrt_rad);
  EXPECT_EQ(shipped.panorama.width, defaults.panorama.width);
  EXPECT_DOUBLE_EQ(shipped.panorama.elevation_min_rad, defaults.panorama.elevation_min_rad);
  EXPECT_DOUBLE_EQ(shipped.panorama.elevation_max_rad, defaults.panorama.elevation_max_rad);
  EXPECT_DOUBLE_EQ(shipped.rgbd.camera.fx, defaults.rgbd.camera.fx);
  EXPECT_DOUBLE_EQ(shipped.sonar.cone_rad, defaults.sonar.cone_rad);
  EXPECT_EQ(shipped.laser.enabled, defaults.laser.enabled);
  const auto record = config::LoadOptions<sim::RecordOptions>(ini.Section("sim_record"));
  EXPECT_EQ(record.seed, sim::RecordOptions{}.seed);
  EXPECT_EQ(record.patrol_period_min, sim::RecordOptions{}.patrol_period_min);
  EXPECT_DOUBLE_EQ(record.patrol_offset_rad, sim::RecordOptions{}.patrol_offset_rad);
}

TEST(ShippedIni, RawlogDefaultsMatchTheCode) {
  const auto ini =
      config::IniFile::Load((evermap::testing::SourceDir() / "ini/rawlog.ini").string());
  const auto shipped = config::LoadOptions<io::RawlogScanOptions>(ini.Section("rawlog_reader"));
  const io::RawlogScanOptions defaults;
  EXPECT_EQ(shipped.decoder_memory_mb, defaults.decoder_memory_mb);
  EXPECT_EQ(shipped.stall_timeout_s, defaults.stall_timeout_s);
}

TEST(ShippedIni, SpectralDefaultsMatchTheCode) {
  const auto ini =
      config::IniFile::Load((evermap::testing::SourceDir() / "ini/spectral.ini").string());
  EXPECT_EQ(config::LoadOptions<spectral::UniformOptions>(ini.Section("spectral_uniform")),
            spectral::UniformOptions{});
  const auto n = config::LoadOptions<spectral::NonUniformOptions>(ini.Section("spectral_nonuniform"));
  const spectral::NonUniformOptions d;
  EXPECT_EQ(n.base_period_s, d.base_period_s);
  EXPECT_EQ(n.harmonics, d.harmonics);
  EXPECT_EQ(n.order, d.order);
  EXPECT_EQ(n.min_span_periods, d.min_span_periods);
}

TEST(ShippedIni, VisionDefaultsMatchTheCode) {
  const auto ini =
      config::IniFile::Load((evermap::testing::SourceDir() / "ini/vision.ini").string());
  // The camera is the simulator's panorama, as ini/sim.ini and the code's PanoramaOptions.
  const sim::PanoramaOptions pano;
  EXPECT_EQ(vision::EquirectCamera::FromConfig(ini.Section("vision_camera")), pano.Camera());
  const auto f = config::LoadOptions<vision::FeatureOptions>(ini.Section("vision_features"));
  const vision::FeatureOptions fd;
  EXPECT_EQ(f.detector, fd.detector);
  EXPECT_EQ(f.max_features, fd.max_features);
  EXPECT_EQ(f.bucket_cols, fd.bucket_cols);
  EXPECT_EQ(f.bucket_rows, fd.bucket_rows);
  EXPECT_EQ(f.candidate_factor, fd.candidate_factor);
  EXPECT_NEAR(f.elevation_min_rad, fd.elevation_min_rad, 1e-12);
  EXPECT_NEAR(f.elevation_max_rad, fd.elevation_max_rad, 1e-12);
  EXPECT_EQ(f.fast_threshold, fd.fast_threshold);
  EXPECT_EQ(f.pyramid_levels, fd.pyramid_levels);
  EXPECT_EQ(f.pyramid_scale, fd.pyramid_scale);
  EXPECT_EQ(f.akaze_threshold, fd.akaze_threshold);
  EXPECT_EQ(f.sift_contrast_threshold, fd.sift_contrast_threshold);
  const auto m = config::LoadOptions<vision::MatchOptions>(ini.Section("vision_matching"));
  const vision::MatchOptions md;
  EXPECT_EQ(m.ratio, md.ratio);
  EXPECT_EQ(m.mutual, md.mutual);
  EXPECT_EQ(m.max_hamming_distance, md.max_hamming_distance);
  const auto y = config::LoadOptions<vision::YawHistogramOptions>(ini.Section("vision_yaw_histogram"));
  const vision::YawHistogramOptions yd;
  EXPECT_EQ(y.bins, yd.bins);
  EXPECT_EQ(y.min_matches, yd.min_matches);
  EXPECT_EQ(y.min_inliers, yd.min_inliers);
  EXPECT_EQ(y.min_peak_ratio, yd.min_peak_ratio);
  EXPECT_NEAR(y.inlier_tolerance_rad, yd.inlier_tolerance_rad, 1e-4);
  EXPECT_EQ(y.refine_iterations, yd.refine_iterations);
  const auto sl = config::LoadOptions<vision::ShortlistOptions>(ini.Section("vision_shortlist"));
  EXPECT_EQ(sl.probe_features, vision::ShortlistOptions{}.probe_features);
  EXPECT_EQ(sl.shortlist_size, vision::ShortlistOptions{}.shortlist_size);
  const auto p = config::LoadOptions<vision::RelativePoseOptions>(ini.Section("vision_relative_pose"));
  const vision::RelativePoseOptions pd;
  EXPECT_EQ(p.model, pd.model);
  EXPECT_EQ(p.general_solver, pd.general_solver);
  EXPECT_NEAR(p.inlier_threshold_rad, pd.inlier_threshold_rad, 1e-12);
  EXPECT_EQ(p.max_iterations, pd.max_iterations);
  EXPECT_EQ(p.confidence, pd.confidence);
  EXPECT_EQ(p.min_matches, pd.min_matches);
  EXPECT_EQ(p.min_inliers, pd.min_inliers);
  EXPECT_EQ(p.min_inlier_ratio, pd.min_inlier_ratio);
  EXPECT_EQ(p.rotation_only_ratio, pd.rotation_only_ratio);
  EXPECT_EQ(p.refine, pd.refine);
  EXPECT_EQ(p.seed, pd.seed);
}

TEST(ShippedIni, RawlogOptionsRejectBadValues) {
  const auto ini = config::IniFile::FromString(
      "[rawlog_reader]\ndecoder_memory_mb = 12xyz\n", "inline.ini");
  try {
    config::LoadOptions<io::RawlogScanOptions>(ini.Section("rawlog_reader"));
    FAIL() << "accepted 12xyz";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("inline.ini"), std::string::npos) << what;
    EXPECT_NE(what.find("decoder_memory_mb"), std::string::npos) << what;
    EXPECT_NE(what.find("12xyz"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace evermap
