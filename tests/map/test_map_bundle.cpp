// The map bundle: round trip, manifest contents, replacing a bundle, and the
// refusals (invalid map, missing parent, a directory that is not a bundle).
#include "evermap/map/map_bundle.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>

#include "evermap/core/byte_io.h"
#include "evermap/core/container.h"
#include "evermap/core/error.h"
#include "evermap/core/sha256.h"
#include "evermap/map/daily_update.h"
#include "evermap/map/day_runs.h"
#include "node_codec.h"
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


// ---- history: applied days as runs, folded day records ----------------------

TEST(MapBundle, DayRunsCollapseGapsAndRepeats) {
  const std::vector<int64_t> days = {12, 3, 4, 4, 5, 10, 11, 20, -2, -1, 3};
  const std::vector<DayRun> runs = ToDayRuns(days);
  EXPECT_EQ(runs, (std::vector<DayRun>{{-2, -1}, {3, 5}, {10, 12}, {20, 20}}));
  EXPECT_EQ(FromDayRuns(runs), (std::vector<int64_t>{-2, -1, 3, 4, 5, 10, 11, 12, 20}));
  EXPECT_TRUE(ToDayRuns({}).empty());
  EXPECT_TRUE(FromDayRuns({}).empty());
}

size_t DaysChunkBytes(const HybridMap& map) {
  const std::vector<uint8_t> bytes = internal::EncodeMapInfo(map).Serialize();
  const Container c = Container::Parse(bytes, "map.evmm", internal::kMapKind, internal::kMapVersion);
  return c.Reader("DAYS").remaining();
}

TEST(MapBundle, AppliedDaysRoundTripAsRuns) {
  testing::TempDir dir;
  HybridMap map = testing::MakeSyntheticMap({.nodes = 2, .features_per_node = 10, .days = 1, .seed = 4});
  map.applied_days = {-5, -4, 0, 1, 2, 7};
  for (int64_t d = 100; d < 1100; ++d) map.applied_days.push_back(d);
  map.applied_days.push_back(5000);
  SaveBundle(map, (dir / "m.evmap").string());
  EXPECT_EQ(LoadBundle((dir / "m.evmap").string()), map);
  // Four runs, however many days they hold.
  const size_t four_runs = DaysChunkBytes(map);
  EXPECT_LE(four_runs, 1u + 4u * 4u);
  map.applied_days.push_back(5001);  // extends the last run
  EXPECT_LE(DaysChunkBytes(map), four_runs + 1);
}

// The version-1 encoders (before history_days): DAYS lists every day, NODE
// ends with its day records. A v2 NODE of a node without folded days is the
// v1 payload plus one byte (folded count 0).
std::vector<uint8_t> OldMapInfo(const HybridMap& map) {
  const std::vector<uint8_t> current = internal::EncodeMapInfo(map).Serialize();
  const Container c = Container::Parse(current, "map.evmm", internal::kMapKind, internal::kMapVersion);
  ContainerWriter old(internal::kMapKind, 1);
  for (const ContainerChunk& chunk : c.chunks()) {
    ByteWriter out;
    if (chunk.tag == FourCC{"DAYS"}) {
      out.VarU64(map.applied_days.size());
      for (int64_t d : map.applied_days) out.VarI64(d);
    } else {
      ByteReader in = c.Reader(chunk);
      out.Bytes(in.Bytes(in.remaining()));
    }
    old.Add(chunk.tag, std::move(out));
  }
  return old.Serialize();
}

std::vector<uint8_t> OldNodes(const HybridMap& map) {
  ContainerWriter old(internal::kNodesKind, 1);
  for (const auto& [id, node] : map.nodes) {
    EXPECT_EQ(node.folded, FoldedDays{});
    ByteWriter out;
    internal::EncodeNode(node, out);
    std::vector<uint8_t> payload = out.Take();
    EXPECT_EQ(payload.back(), 0u);
    payload.pop_back();
    old.Add(internal::kNodeTag, std::move(payload));
  }
  return old.Serialize();
}

TEST(MapBundle, LoadsVersionOneMapInfoAndNodes) {
  const HybridMap map = testing::MakeSyntheticMap({.nodes = 3, .features_per_node = 20, .days = 5, .seed = 6});
  HybridMap loaded;
  internal::DecodeMapInfo(
      Container::Parse(OldMapInfo(map), "old.evmm", internal::kMapKind, internal::kMapVersion), loaded);
  internal::DecodeNodes(
      Container::Parse(OldNodes(map), "old.evmn", internal::kNodesKind, internal::kNodesVersion), loaded);
  EXPECT_EQ(loaded, map);
  EXPECT_EQ(loaded.applied_days.size(), 5u);

  // An old list that is not strictly ascending is rejected while decoding.
  HybridMap bad = map;
  bad.applied_days = {7, 7};
  HybridMap out;
  EXPECT_THROW(internal::DecodeMapInfo(Container::Parse(OldMapInfo(bad), "old.evmm", internal::kMapKind,
                                                        internal::kMapVersion),
                                       out),
               DataError);
}

TEST(MapBundle, HostileDayRunsAreRejected) {
  HybridMap map = testing::MakeSyntheticMap({.nodes = 1, .features_per_node = 5, .days = 1, .seed = 7});
  auto with_days = [&](const std::function<void(ByteWriter&)>& days) {
    const std::vector<uint8_t> current = internal::EncodeMapInfo(map).Serialize();
    const Container c = Container::Parse(current, "map.evmm", internal::kMapKind, internal::kMapVersion);
    ContainerWriter w(internal::kMapKind, internal::kMapVersion);
    for (const ContainerChunk& chunk : c.chunks()) {
      ByteWriter out;
      if (chunk.tag == FourCC{"DAYS"}) {
        days(out);
      } else {
        ByteReader in = c.Reader(chunk);
        out.Bytes(in.Bytes(in.remaining()));
      }
      w.Add(chunk.tag, std::move(out));
    }
    HybridMap m;
    internal::DecodeMapInfo(Container::Parse(w.Serialize(), "m.evmm", internal::kMapKind, internal::kMapVersion),
                            m);
    return m.applied_days;
  };
  EXPECT_EQ(with_days([](ByteWriter& o) {
              o.VarU64(2);
              o.VarI64(1);
              o.VarU64(2);
              o.VarI64(5);
              o.VarU64(0);
            }),
            (std::vector<int64_t>{1, 2, 3, 5}));
  // A run of 2^40 days (an allocation bomb), adjacent and overlapping runs.
  EXPECT_THROW(with_days([](ByteWriter& o) {
                 o.VarU64(1);
                 o.VarI64(0);
                 o.VarU64(uint64_t{1} << 40);
               }),
               DataError);
  EXPECT_THROW(with_days([](ByteWriter& o) {
                 o.VarU64(2);
                 o.VarI64(1);
                 o.VarU64(1);
                 o.VarI64(3);
                 o.VarU64(0);
               }),
               DataError);
  EXPECT_THROW(with_days([](ByteWriter& o) {
                 o.VarU64(2);
                 o.VarI64(1);
                 o.VarU64(5);
                 o.VarI64(3);
                 o.VarU64(0);
               }),
               DataError);
}

TEST(MapBundle, FoldingKeepsTheLatestRecordsAndAddsUpTheRest) {
  testing::TempDir dir;
  const HybridMap full = testing::MakeSyntheticMap({.nodes = 3, .features_per_node = 30, .days = 10, .seed = 11});
  HybridMap map = full;
  FoldDayRecords(map, 4);
  ASSERT_EQ(map.Validate(), std::nullopt);
  for (const auto& [id, node] : map.nodes) {
    const std::vector<DayRecord>& all = full.nodes.at(id).days;
    ASSERT_EQ(all.size(), 10u);
    EXPECT_EQ(node.days, std::vector<DayRecord>(all.end() - 4, all.end())) << "node " << id;
    FoldedDays expected;
    expected.days = 6;
    expected.first_day = all[0].day;
    expected.last_day = all[5].day;
    for (size_t i = 0; i < 6; ++i) {
      expected.static_matches += all[i].static_matches;
      expected.adaptive_matches += all[i].adaptive_matches;
      expected.added += all[i].added;
      expected.promoted += all[i].promoted;
      expected.forgotten += all[i].forgotten;
    }
    EXPECT_EQ(node.folded, expected) << "node " << id;
    EXPECT_GT(expected.added, 0u);
  }
  // Nothing more to fold at the same limit; the summary round-trips.
  HybridMap again = map;
  FoldDayRecords(again, 4);
  EXPECT_EQ(again, map);
  SaveBundle(map, (dir / "m.evmap").string());
  EXPECT_EQ(LoadBundle((dir / "m.evmap").string()), map);

  // A late record of a day before the folded ones is folded, even with room.
  HybridMap late = map;
  MapNode& node = late.nodes.begin()->second;
  DayRecord old = node.days.front();
  old.day = node.folded.first_day - 3;
  node.days.insert(node.days.begin(), old);
  FoldDayRecords(late, 100);
  EXPECT_EQ(node.days.size(), 4u);
  EXPECT_EQ(node.folded.days, 7u);
  EXPECT_EQ(node.folded.first_day, old.day);
  EXPECT_EQ(late.Validate(), std::nullopt);

  // Folded days that do not precede the kept records are invalid.
  HybridMap wrong = map;
  wrong.nodes.begin()->second.folded.last_day = wrong.nodes.begin()->second.days.front().day;
  EXPECT_NE(wrong.Validate(), std::nullopt);
}

// The bundle of a 10-node map after `days` synthetic daily updates with the
// memory held fixed (only the history grows), folded at `keep` records.
uint64_t BundleBytesAfter(const HybridMap& base, int days, size_t keep, const fs::path& dir) {
  HybridMap map = base;
  for (int d = 1; d <= days; ++d) {
    const int64_t day = 30000 + d;
    for (auto& [id, node] : map.nodes) {
      DayRecord r;
      r.day = day;
      r.view_time = node.created + d * 864'000'000'000LL + id;
      r.static_matches = 40 + static_cast<uint32_t>((d * 7 + id) % 50);
      r.adaptive_matches = 60 + static_cast<uint32_t>((d * 13 + id) % 70);
      r.yaw_rad = 0.001 * d;
      r.added = static_cast<uint32_t>(d % 17);
      r.promoted = static_cast<uint32_t>(d % 5);
      r.forgotten = static_cast<uint32_t>(d % 11);
      r.ltm_size = 300;
      r.stm_size = 120;
      node.days.push_back(r);
    }
    map.applied_days.push_back(day);
    FoldDayRecords(map, keep);
  }
  const fs::path bundle = dir / ("m" + std::to_string(days) + "_" + std::to_string(keep) + ".evmap");
  SaveBundle(map, bundle.string());
  uint64_t bytes = 0;
  for (const auto& e : fs::directory_iterator(bundle)) bytes += fs::file_size(e.path());
  return bytes;
}

TEST(MapBundle, HistoryDoesNotGrowWithTheMapsAge) {
  testing::TempDir dir;
  HybridMap base = testing::MakeSyntheticMap({.nodes = 10, .features_per_node = 40, .days = 0, .seed = 12});
  base.applied_days.clear();
  const uint64_t at100 = BundleBytesAfter(base, 100, 90, dir.path());
  const uint64_t at400 = BundleBytesAfter(base, 400, 90, dir.path());
  // Only the folded sums and the manifest's day count gain digits.
  EXPECT_LE(at400, at100 + 10 * 8 + 16) << at100 << " -> " << at400;
  // Without folding the same history costs ~30 B per node and day.
  EXPECT_GT(BundleBytesAfter(base, 400, 100000, dir.path()), at100 + 10 * 300 * 20);
}

}  // namespace
}  // namespace evermap::map
