// Every damaged bundle file - truncated at 0/10/50/99 %, bytes flipped with
// a fixed seed, deleted - is a DataError or IoError naming the file; the
// load writes nothing, and the intact original bundle still loads. With the
// manifest rewritten to match the damage, the container and decoders catch
// it themselves and name the file and the chunk or byte.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/core/sha256.h"
#include "evermap/map/map_bundle.h"
#include "store_fixtures.h"
#include "test_files.h"

namespace evermap::map {
namespace {

namespace fs = std::filesystem;

const char* const kFiles[] = {"manifest.json", "graph.graph", "nodes.evmn", "map.evmm"};

class BundleCorruption : public ::testing::Test {
 protected:
  void SetUp() override {
    map_ = testing::MakeSyntheticMap({.nodes = 4, .features_per_node = 30, .days = 3, .seed = 21});
    original_ = dir_ / "good.evmap";
    SaveBundle(map_, original_.string());
  }

  // A fresh copy of the good bundle to damage.
  fs::path Copy() {
    const fs::path copy = dir_ / ("bad" + std::to_string(copies_++) + ".evmap");
    fs::copy(original_, copy);
    return copy;
  }

  // Loads a damaged bundle: must throw DataError or IoError whose message
  // names `file`, must not change any file of it, and the original must
  // still load.
  void ExpectRejected(const fs::path& bundle, const std::string& file, const std::string& what) {
    std::map<std::string, std::vector<uint8_t>> before;
    for (const char* name : kFiles) {
      if (fs::exists(bundle / name)) before[name] = testing::ReadBytes(bundle / name);
    }
    std::string message;
    try {
      (void)LoadBundle(bundle.string());
      ADD_FAILURE() << what << ": loaded";
    } catch (const DataError& e) {
      message = e.what();
    } catch (const IoError& e) {
      message = e.what();
    }
    EXPECT_NE(message.find(file), std::string::npos) << what << ": " << message;
    for (const auto& [name, bytes] : before) {
      EXPECT_EQ(testing::ReadBytes(bundle / name), bytes) << what << ": load modified " << name;
    }
    EXPECT_EQ(LoadBundle(original_.string()), map_) << what;
  }

  // Rewrites manifest.json so it matches the current bytes of `file`.
  static void RefreshManifest(const fs::path& bundle, const std::string& file) {
    const auto bytes = testing::ReadBytes(bundle / "manifest.json");
    auto j = nlohmann::json::parse(bytes.begin(), bytes.end());
    const auto content = testing::ReadBytes(bundle / file);
    j["files"][file]["size"] = content.size();
    j["files"][file]["sha256"] = Sha256Hex(content);
    const std::string text = j.dump(2);
    testing::WriteBytes(bundle / "manifest.json", std::vector<uint8_t>(text.begin(), text.end()));
  }

  testing::TempDir dir_;
  HybridMap map_;
  fs::path original_;
  int copies_ = 0;
};

TEST_F(BundleCorruption, TruncatedFiles) {
  for (const char* file : kFiles) {
    for (int percent : {0, 10, 50, 99}) {
      const fs::path bundle = Copy();
      auto bytes = testing::ReadBytes(bundle / file);
      bytes.resize(bytes.size() * static_cast<size_t>(percent) / 100);
      testing::WriteBytes(bundle / file, bytes);
      ExpectRejected(bundle, file, std::string(file) + " cut at " + std::to_string(percent) + "%");
    }
  }
}

TEST_F(BundleCorruption, FlippedBytes) {
  std::mt19937_64 rng(1234);
  for (const char* file : kFiles) {
    for (int trial = 0; trial < 6; ++trial) {
      const fs::path bundle = Copy();
      auto bytes = testing::ReadBytes(bundle / file);
      const int flips = 1 + trial % 3;
      for (int k = 0; k < flips; ++k) {
        const size_t at = std::uniform_int_distribution<size_t>(0, bytes.size() - 1)(rng);
        bytes[at] ^= static_cast<uint8_t>(1u << std::uniform_int_distribution<int>(0, 7)(rng));
      }
      testing::WriteBytes(bundle / file, bytes);
      // A flip inside manifest.json can land in whitespace or change nothing
      // the loader checks only if it is harmless; everywhere else it must fail.
      std::string what = std::string(file) + " flip trial " + std::to_string(trial);
      if (std::string(file) == "manifest.json") {
        try {
          const HybridMap loaded = LoadBundle(bundle.string());
          EXPECT_EQ(loaded, map_) << what << ": accepted a manifest flip that changed the map";
          continue;
        } catch (const Error&) {
        }
      }
      ExpectRejected(bundle, file, what);
    }
  }
}

TEST_F(BundleCorruption, DeletedFiles) {
  for (const char* file : kFiles) {
    const fs::path bundle = Copy();
    fs::remove(bundle / file);
    ExpectRejected(bundle, file, std::string(file) + " deleted");
  }
}

TEST_F(BundleCorruption, GrownFileIsRejected) {
  const fs::path bundle = Copy();
  auto bytes = testing::ReadBytes(bundle / "nodes.evmn");
  bytes.push_back(0);
  testing::WriteBytes(bundle / "nodes.evmn", bytes);
  ExpectRejected(bundle, "nodes.evmn", "nodes.evmn grown");
}

// Damage that a matching manifest would let through the checksum: the
// container layer or the decoders must still catch it and say where.
TEST_F(BundleCorruption, ContainerAndDecodersCatchDamageBehindMatchingManifest) {
  std::mt19937_64 rng(99);
  for (const char* file : {"nodes.evmn", "map.evmm"}) {
    for (int percent : {0, 10, 50, 99}) {
      const fs::path bundle = Copy();
      auto bytes = testing::ReadBytes(bundle / file);
      bytes.resize(bytes.size() * static_cast<size_t>(percent) / 100);
      testing::WriteBytes(bundle / file, bytes);
      RefreshManifest(bundle, file);
      ExpectRejected(bundle, file, std::string(file) + " cut at " + std::to_string(percent) + "% + manifest");
    }
    for (int trial = 0; trial < 8; ++trial) {
      const fs::path bundle = Copy();
      auto bytes = testing::ReadBytes(bundle / file);
      const size_t at = std::uniform_int_distribution<size_t>(0, bytes.size() - 1)(rng);
      bytes[at] ^= 0x10;
      testing::WriteBytes(bundle / file, bytes);
      RefreshManifest(bundle, file);
      ExpectRejected(bundle, file, std::string(file) + " flip + manifest");
    }
  }
  // A truncated node table names the chunk or byte offset.
  const fs::path bundle = Copy();
  auto bytes = testing::ReadBytes(bundle / "nodes.evmn");
  bytes.resize(bytes.size() / 2);
  testing::WriteBytes(bundle / "nodes.evmn", bytes);
  RefreshManifest(bundle, "nodes.evmn");
  try {
    (void)LoadBundle(bundle.string());
    FAIL();
  } catch (const DataError& e) {
    const std::string m = e.what();
    EXPECT_TRUE(m.find("chunk") != std::string::npos || m.find("byte") != std::string::npos) << m;
  }
}

TEST_F(BundleCorruption, GraphFileThatDisagreesWithTheMap) {
  const fs::path bundle = Copy();
  const std::string text = "VERTEX2 10 0 0 0\nVERTEX2 12 1 0 0\nFIX 10\n";
  testing::WriteBytes(bundle / "graph.graph", std::vector<uint8_t>(text.begin(), text.end()));
  RefreshManifest(bundle, "graph.graph");
  ExpectRejected(bundle, "graph.graph", "replaced graph.graph");
}

TEST_F(BundleCorruption, ManifestCountsMustMatch) {
  const fs::path bundle = Copy();
  const auto bytes = testing::ReadBytes(bundle / "manifest.json");
  auto j = nlohmann::json::parse(bytes.begin(), bytes.end());
  j["counts"]["ltm_features"] = j["counts"]["ltm_features"].get<uint64_t>() + 1;
  const std::string text = j.dump();
  testing::WriteBytes(bundle / "manifest.json", std::vector<uint8_t>(text.begin(), text.end()));
  ExpectRejected(bundle, "manifest.json", "ltm count off by one");
}

TEST_F(BundleCorruption, UnsupportedFormatVersion) {
  const fs::path bundle = Copy();
  const auto bytes = testing::ReadBytes(bundle / "manifest.json");
  auto j = nlohmann::json::parse(bytes.begin(), bytes.end());
  j["format_version"] = kBundleFormatVersion + 1;
  const std::string text = j.dump();
  testing::WriteBytes(bundle / "manifest.json", std::vector<uint8_t>(text.begin(), text.end()));
  ExpectRejected(bundle, "manifest.json", "future format version");
}

// Issue 18 row 18 (b): every manifest field is validated strictly - the
// message names manifest.json, the field and the expected form.
TEST_F(BundleCorruption, ManifestFieldsAreValidatedStrictly) {
  using Edit = std::function<void(nlohmann::json&)>;
  const std::string sha_a = std::string(64, 'a');
  const std::vector<std::tuple<std::string, Edit, std::string>> cases = {
      {"saved_utc yesterday", [](auto& j) { j["saved_utc"] = "yesterday"; },
       "manifest.json: field \"saved_utc\" = \"yesterday\": expected an ISO-8601 UTC time "
       "YYYY-MM-DDTHH:MM:SS[.fff]Z, e.g. 2026-11-03T10:00:00.000Z"},
      {"saved_utc without Z", [](auto& j) { j["saved_utc"] = "2026-11-03T10:00:00.000"; }, "field \"saved_utc\""},
      {"saved_utc no calendar day", [](auto& j) { j["saved_utc"] = "2026-02-30T10:00:00Z"; }, "field \"saved_utc\""},
      {"saved_utc hour 25", [](auto& j) { j["saved_utc"] = "2026-02-03T25:00:00Z"; }, "field \"saved_utc\""},
      {"saved_utc a number", [](auto& j) { j["saved_utc"] = 1700000000; }, "field \"saved_utc\" must be a string"},
      {"format_version 0", [](auto& j) { j["format_version"] = 0; }, "format_version 0 is not supported"},
      {"format_version 1.5", [](auto& j) { j["format_version"] = 1.5; },
       "field \"format_version\" = 1.5: expected a non-negative integer"},
      {"format_version text", [](auto& j) { j["format_version"] = "1"; }, "field \"format_version\" = \"1\""},
      {"negative count", [](auto& j) { j["counts"]["nodes"] = -4; },
       "manifest.json counts: field \"nodes\" = -4: expected a non-negative integer <= 1099511627776"},
      {"huge count", [](auto& j) { j["counts"]["edges"] = uint64_t{1} << 50; }, "field \"edges\" = 1125899906842624"},
      {"unknown count", [](auto& j) { j["counts"]["extra"] = 1; }, "manifest.json counts: unknown field \"extra\""},
      {"unknown top-level field", [](auto& j) { j["comment"] = "hi"; }, "manifest.json: unknown field \"comment\""},
      {"empty software", [](auto& j) { j["created_by"]["software"] = ""; },
       "manifest.json created_by: field \"software\" = \"\": expected 1..200 printable ASCII characters"},
      {"control bytes in version", [](auto& j) { j["created_by"]["version"] = "1\n2"; }, "field \"version\" = \"1\\x0a2\""},
      {"sha256 upper case", [&](auto& j) { j["files"]["map.evmm"]["sha256"] = std::string(64, 'A'); },
       "files \"map.evmm\": sha256 = \"" + std::string(64, 'A') + "\": expected 64 lower-case hex digits"},
      {"sha256 short", [&](auto& j) { j["files"]["map.evmm"]["sha256"] = sha_a.substr(1); }, "sha256 = \""},
      {"file size 2^60", [](auto& j) { j["files"]["nodes.evmn"]["size"] = uint64_t{1} << 60; },
       "files \"nodes.evmn\": field \"size\" = 1152921504606846976: expected a non-negative integer <= 17179869184"},
      {"unknown file field", [](auto& j) { j["files"]["graph.graph"]["mtime"] = 3; }, "unknown field \"mtime\""},
      {"long unknown file", [](auto& j) { j["files"][std::string(5000, 'f')] = nlohmann::json::object(); },
       "files \"" + std::string(80, 'f') + "\u2026 (5000 bytes)\": not a file of a map bundle"},
  };
  for (const auto& [what, edit, expected] : cases) {
    const fs::path bundle = Copy();
    const auto bytes = testing::ReadBytes(bundle / "manifest.json");
    auto j = nlohmann::json::parse(bytes.begin(), bytes.end());
    edit(j);
    const std::string text = j.dump(2);
    testing::WriteBytes(bundle / "manifest.json", std::vector<uint8_t>(text.begin(), text.end()));
    try {
      (void)ReadBundleManifest(bundle.string());
      ADD_FAILURE() << what << ": accepted";
    } catch (const DataError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(expected), std::string::npos) << what << ": " << m;
      EXPECT_EQ(m.rfind((bundle / "manifest.json").string(), 0), 0u) << what << ": " << m;
      EXPECT_LT(m.size(), 600u) << what;
    }
    ExpectRejected(bundle, "manifest.json", what);
  }
}

TEST_F(BundleCorruption, ManifestWithDuplicateFieldsIsRejected) {
  const fs::path bundle = Copy();
  const auto bytes = testing::ReadBytes(bundle / "manifest.json");
  std::string text(bytes.begin(), bytes.end());
  // A second saved_utc after the first: JSON parsers silently keep one.
  text.insert(text.find('{') + 1, "\n  \"saved_utc\": \"2020-01-01T00:00:00.000Z\",");
  testing::WriteBytes(bundle / "manifest.json", std::vector<uint8_t>(text.begin(), text.end()));
  try {
    (void)ReadBundleManifest(bundle.string());
    ADD_FAILURE() << "accepted";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()), (bundle / "manifest.json").string() + ": duplicate field \"saved_utc\"");
  }
  // What SaveBundle writes passes: the good bundle's saved_utc is a UTC time.
  const BundleManifest good = ReadBundleManifest(original_.string());
  EXPECT_EQ(good.saved_utc.size(), 24u) << good.saved_utc;
  EXPECT_EQ(good.saved_utc.back(), 'Z');
}

}  // namespace
}  // namespace evermap::map
