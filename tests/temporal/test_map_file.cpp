// .evtm files: round trip, and clear errors for corrupt or truncated files.
#include <gtest/gtest.h>

#include <random>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/temporal/temporal_map.h"
#include "synthetic_place.h"
#include "test_files.h"

namespace evermap::temporal {
namespace {

using testing::Monday;

TemporalMap SmallMap() {
  OctreeOptions o;
  o.resolution_m = 0.5;
  TemporalMap map;
  map.octree = o;
  for (const char* name : {"kitchen", "sofa"}) {
    PlaceMapBuilder b({name, {1.0, 2.0, 0.5}}, o);
    b.SetReference({Eigen::Vector3f(1, 2, 3), Eigen::Vector3f(4, 5, 6)});
    for (int h = 0; h < 24 * 9; h += 3) {
      const Ticks t = Monday() + Ticks{h} * 3600 * kTicksPerSecond;
      const Cloud pts = testing::SyntheticScan(t);
      b.Insert(t, Eigen::Vector3f(0, 0, 1), pts);
    }
    map.places.push_back(b.Finish());
  }
  return map;
}

TEST(MapFile, RoundTripKeepsCellsModelsAndPlaces) {
  const TemporalMap a = SmallMap();
  const evermap::testing::TempDir dir;
  const std::string path = (dir / "m.evtm").string();
  SaveTemporalMap(a, path);
  const TemporalMap b = LoadTemporalMap(path);
  ASSERT_EQ(b.places.size(), 2u);
  EXPECT_EQ(b.octree.resolution_m, 0.5);
  for (size_t i = 0; i < 2; ++i) {
    const PlaceMap &pa = a.places[i], &pb = b.places[i];
    EXPECT_EQ(pa.name(), pb.name());
    EXPECT_EQ(pa.CellKeys(), pb.CellKeys());
    EXPECT_EQ(pa.reference_cloud(), pb.reference_cloud());
    EXPECT_EQ(pa.stats().samples, pb.stats().samples);
    EXPECT_DOUBLE_EQ(pa.def().pose.yaw, pb.def().pose.yaw);
    const double t = ToUnixSeconds(ParseIsoUtc("2026-11-17T10:00"));
    EXPECT_EQ(pa.PredictAll(t, 4), pb.PredictAll(t, 4));
    EXPECT_EQ(pa.PredictAll(t, 1), pb.PredictAll(t, 1));
  }
  // Saving the loaded map gives the same bytes.
  EXPECT_EQ(SerializeTemporalMap(a), SerializeTemporalMap(b));
}

TEST(MapFile, TruncatedFilesAreDataErrorsNamingTheFile) {
  const std::vector<uint8_t> bytes = SerializeTemporalMap(SmallMap());
  for (double f : {0.0, 0.1, 0.5, 0.99}) {
    std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<long>(f * bytes.size()));
    try {
      ParseTemporalMap(cut, "cut.evtm");
      ADD_FAILURE() << "truncation at " << f << " accepted";
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find("cut.evtm"), std::string::npos) << e.what();
    }
  }
}

TEST(MapFile, ByteFlipsAreDetected) {
  const std::vector<uint8_t> bytes = SerializeTemporalMap(SmallMap());
  std::mt19937_64 rng(42);
  std::uniform_int_distribution<size_t> pos(0, bytes.size() - 1);
  for (int i = 0; i < 50; ++i) {
    std::vector<uint8_t> bad = bytes;
    bad[pos(rng)] ^= static_cast<uint8_t>(1u << (i % 8));
    EXPECT_THROW(ParseTemporalMap(bad, "flip.evtm"), DataError) << "flip " << i;
  }
}

TEST(MapFile, MissingFileIsAnIoError) {
  EXPECT_THROW(LoadTemporalMap("/nonexistent/dir/m.evtm"), IoError);
}

TEST(Places, ShippedPlacesIniHasTheEightOfficePlaces) {
  const auto ini = config::IniFile::Load((evermap::testing::SourceDir() / "ini/places.ini").string());
  const std::vector<PlaceDef> places = LoadPlaces(ini);
  ASSERT_EQ(places.size(), 8u);
  EXPECT_EQ(places[0].name, "kitchen");
  EXPECT_DOUBLE_EQ(places[0].pose.x, 3.0);
  EXPECT_NEAR(places[0].pose.yaw, 1.5707963267948966, 1e-12);
}

TEST(Places, StrictReading) {
  const auto bad = config::IniFile::FromString("[kitchen]\nx_m = 1\ny_m = 2\nyaw_deg = 90\nz_m = 3\n", "p.ini");
  EXPECT_THROW(LoadPlaces(bad), ConfigError);
  const auto missing = config::IniFile::FromString("[kitchen]\nx_m = 1\nyaw_deg = 90\n", "p.ini");
  EXPECT_THROW(LoadPlaces(missing), ConfigError);
  const auto junk = config::IniFile::FromString("[kitchen]\nx_m = 1xyz\ny_m = 2\nyaw_deg = 90\n", "p.ini");
  EXPECT_THROW(LoadPlaces(junk), ConfigError);
}

TEST(Options, ShippedTemporalIniLoadsStrictly) {
  const auto ini = config::IniFile::Load((evermap::testing::SourceDir() / "ini/temporal.ini").string());
  EXPECT_NO_THROW(config::LoadOptions<OctreeOptions>(ini.Section("temporal_octree")));
  EXPECT_NO_THROW(config::LoadOptions<RegistrationOptions>(ini.Section("temporal_registration")));
  EXPECT_NO_THROW(config::LoadOptions<LocalisationOptions>(ini.Section("temporal_localisation")));
  EXPECT_NO_THROW(ini.ExpectAllConsumed());
  const auto bad = config::IniFile::FromString("[temporal_octree]\nresolution_m = 0\n", "t.ini");
  EXPECT_THROW(config::LoadOptions<OctreeOptions>(bad.Section("temporal_octree")), ConfigError);
  OctreeOptions o;
  o.min_range_m = 6;
  EXPECT_TRUE(o.Validate().has_value());
}

}  // namespace
}  // namespace evermap::temporal
