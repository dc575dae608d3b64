// The map bundle: round trip, manifest contents, replacing a bundle, and the
// refusals (invalid map, missing parent, a directory that is not a bundle).
#include "evermap/map/map_bundle.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "evermap/core/error.h"
#include "evermap/core/sha256.h"
#include "store_fixtures.h"
#include "test_files.h"

namespace evermap::map {
namespace {

namespace fs = std::filesystem;

size_t EntriesIn(const fs::path& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(MapBundle, RoundTripIsExact) {
  testing::TempDir dir;
  const HybridMap map = testing::MakeSyntheticMap({.nodes = 6, .features_per_node = 50, .days = 4, .seed = 2});
  ASSERT_EQ(map.Validate(), std::nullopt);
  // The fixture must exercise STM, LTM and forgotten features.
  const auto& memory = map.nodes.begin()->second.adaptive.memory();
  ASSERT_GT(memory.Count(memory::Store::kShortTerm), 0u);
  ASSERT_GT(memory.Count(memory::Store::kLongTerm), 0u);
  ASSERT_EQ(map.nodes.begin()->second.days.size(), 4u);

  const std::string bundle = (dir / "office.evmap").string();
  SaveBundle(map, bundle);
  EXPECT_EQ(LoadBundle(bundle), map);
  EXPECT_EQ(LoadBundle(bundle + "/"), map);
  // Only the bundle is left in the parent directory.
  EXPECT_EQ(EntriesIn(dir.path()), 1u);
  EXPECT_EQ(EntriesIn(bundle), 4u);
}

TEST(MapBundle, EmptyMapRoundTrips) {
  testing::TempDir dir;
  HybridMap map;
  map.teach_source = "nothing";
  SaveBundle(map, (dir / "empty.evmap").string());
  EXPECT_EQ(LoadBundle((dir / "empty.evmap").string()), map);
}

TEST(MapBundle, ManifestListsSizesAndChecksums) {
  testing::TempDir dir;
  const HybridMap map = testing::MakeSyntheticMap({.nodes = 3, .features_per_node = 20, .days = 2, .seed = 3});
  const fs::path bundle = dir / "m.evmap";
  SaveBundle(map, bundle.string(), BundleCreationInfo{"evermap", "9.8.7"});

  const auto bytes = testing::ReadBytes(bundle / "manifest.json");
  const auto j = nlohmann::json::parse(bytes.begin(), bytes.end());
  EXPECT_EQ(j.at("format_version"), kBundleFormatVersion);
  EXPECT_EQ(j.at("created_by").at("version"), "9.8.7");
  EXPECT_EQ(j.at("counts").at("nodes"), 3);
  EXPECT_EQ(j.at("counts").at("edges"), map.graph.edges.size());
  EXPECT_EQ(j.at("counts").at("applied_days"), 2);
  for (const char* name : {"map.evmm", "nodes.evmn", "graph.graph"}) {
    const auto file = testing::ReadBytes(bundle / name);
    EXPECT_EQ(j.at("files").at(name).at("size"), file.size()) << name;
    EXPECT_EQ(j.at("files").at(name).at("sha256"), Sha256Hex(file)) << name;
  }
  const BundleManifest m = ReadBundleManifest(bundle.string());
  EXPECT_EQ(m.creator.version, "9.8.7");
  EXPECT_EQ(m.nodes, 3u);
  EXPECT_EQ(m.files.size(), 3u);
  uint64_t ltm = 0;
  for (const auto& [id, node] : map.nodes) ltm += node.adaptive.memory().Count(memory::Store::kLongTerm);
  EXPECT_EQ(m.ltm_features, ltm);
  EXPECT_EQ(m.saved_utc.size(), 24u) << m.saved_utc;
}

TEST(MapBundle, SaveReplacesAnExistingBundle) {
  testing::TempDir dir;
  const std::string bundle = (dir / "b.evmap").string();
  const HybridMap first = testing::MakeSyntheticMap({.nodes = 4, .seed = 4});
  const HybridMap second = testing::MakeSyntheticMap({.nodes = 7, .seed = 5});
  SaveBundle(first, bundle);
  SaveBundle(second, bundle);
  EXPECT_EQ(LoadBundle(bundle), second);
  EXPECT_EQ(EntriesIn(dir.path()), 1u);
}

TEST(MapBundle, RefusesInvalidMapAndKeepsOldBundle) {
  testing::TempDir dir;
  const std::string bundle = (dir / "b.evmap").string();
  const HybridMap good = testing::MakeSyntheticMap({.nodes = 3, .seed = 6});
  SaveBundle(good, bundle);
  HybridMap bad = good;
  bad.graph.edges.front().to = 9999;
  EXPECT_THROW(SaveBundle(bad, bundle), DataError);
  HybridMap bad_info = good;
  bad_info.graph.edges.front().information(0, 0) = -5;
  EXPECT_THROW(SaveBundle(bad_info, bundle), DataError);
  EXPECT_EQ(LoadBundle(bundle), good);
  EXPECT_EQ(EntriesIn(dir.path()), 1u) << "no temporary directory left behind";
}

TEST(MapBundle, RefusesToReplaceSomethingElse) {
  testing::TempDir dir;
  const HybridMap map = testing::MakeSyntheticMap({.nodes = 2, .seed = 7});
  fs::create_directory(dir / "docs");
  std::ofstream(dir / "docs" / "thesis.tex") << "precious";
  EXPECT_THROW(SaveBundle(map, (dir / "docs").string()), IoError);
  EXPECT_TRUE(fs::exists(dir / "docs" / "thesis.tex"));
  std::ofstream(dir / "file.evmap") << "not a directory";
  EXPECT_THROW(SaveBundle(map, (dir / "file.evmap").string()), IoError);
  // An empty directory may become a bundle.
  fs::create_directory(dir / "empty.evmap");
  SaveBundle(map, (dir / "empty.evmap").string());
  EXPECT_EQ(LoadBundle((dir / "empty.evmap").string()), map);
}

TEST(MapBundle, MissingParentOrBundleIsIoError) {
  testing::TempDir dir;
  const HybridMap map = testing::MakeSyntheticMap({.nodes = 2, .seed = 8});
  EXPECT_THROW(SaveBundle(map, (dir / "no" / "such" / "m.evmap").string()), IoError);
  try {
    LoadBundle((dir / "missing.evmap").string());
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.evmap"), std::string::npos) << e.what();
  }
}

TEST(MapBundle, SavingIsDeterministicApartFromTheTimestamp) {
  testing::TempDir dir;
  const HybridMap map = testing::MakeSyntheticMap({.nodes = 3, .seed = 9});
  SaveBundle(map, (dir / "a.evmap").string());
  SaveBundle(map, (dir / "b.evmap").string());
  for (const char* name : {"map.evmm", "nodes.evmn", "graph.graph"}) {
    EXPECT_EQ(testing::ReadBytes(dir / "a.evmap" / name), testing::ReadBytes(dir / "b.evmap" / name)) << name;
  }
}

}  // namespace
}  // namespace evermap::map
