#include "manifest.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <set>

#include "evermap/core/error.h"

namespace evermap::map::internal {
namespace {

using nlohmann::json;

constexpr const char* kFormatName = "evermap map bundle";

const json& Field(const json& object, const char* key, const std::string& where) {
  if (!object.is_object() || !object.contains(key)) {
    throw DataError(where + ": missing field \"" + key + "\"");
  }
  return object.at(key);
}

uint64_t Unsigned(const json& object, const char* key, const std::string& where) {
  const json& v = Field(object, key, where);
  if (!v.is_number_unsigned()) throw DataError(where + ": field \"" + key + "\" must be a non-negative integer");
  return v.get<uint64_t>();
}

std::string Text(const json& object, const char* key, const std::string& where) {
  const json& v = Field(object, key, where);
  if (!v.is_string()) throw DataError(where + ": field \"" + key + "\" must be a string");
  return v.get<std::string>();
}

bool IsLowerHex64(const std::string& s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

}  // namespace

std::string FormatManifest(const BundleManifest& m) {
  json files = json::object();
  for (const BundleFileInfo& f : m.files) files[f.name] = {{"size", f.size}, {"sha256", f.sha256}};
  const json j = {
      {"format", kFormatName},
      {"format_version", m.format_version},
      {"created_by", {{"software", m.creator.software}, {"version", m.creator.version}}},
      {"saved_utc", m.saved_utc},
      {"counts",
       {{"nodes", m.nodes},
        {"edges", m.edges},
        {"applied_days", m.applied_days},
        {"ltm_features", m.ltm_features},
        {"stm_features", m.stm_features}}},
      {"files", files},
  };
  return j.dump(2) + "\n";
}

bool IsBundleManifest(std::string_view text) {
  const json j = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  return j.is_object() && j.contains("format") && j.at("format").is_string() &&
         j.at("format").get<std::string>() == kFormatName;
}

BundleManifest ParseManifest(std::string_view text, const std::string& source_name) {
  json j;
  try {
    j = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    throw DataError(source_name + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw DataError(source_name + ": not a JSON object");
  if (Text(j, "format", source_name) != kFormatName) {
    throw DataError(source_name + ": \"format\" is not \"" + std::string(kFormatName) + "\"");
  }
  BundleManifest m;
  const uint64_t version = Unsigned(j, "format_version", source_name);
  if (version < 1 || version > static_cast<uint64_t>(kBundleFormatVersion)) {
    throw DataError(source_name + ": format_version " + std::to_string(version) +
                    " is not supported (this evermap reads 1.." + std::to_string(kBundleFormatVersion) + ")");
  }
  m.format_version = static_cast<int>(version);
  const json& creator = Field(j, "created_by", source_name);
  m.creator.software = Text(creator, "software", source_name + " created_by");
  m.creator.version = Text(creator, "version", source_name + " created_by");
  m.saved_utc = Text(j, "saved_utc", source_name);
  const json& counts = Field(j, "counts", source_name);
  const std::string counts_where = source_name + " counts";
  m.nodes = Unsigned(counts, "nodes", counts_where);
  m.edges = Unsigned(counts, "edges", counts_where);
  m.applied_days = Unsigned(counts, "applied_days", counts_where);
  m.ltm_features = Unsigned(counts, "ltm_features", counts_where);
  m.stm_features = Unsigned(counts, "stm_features", counts_where);

  const json& files = Field(j, "files", source_name);
  if (!files.is_object()) throw DataError(source_name + ": \"files\" must be an object");
  const std::set<std::string> expected = {kMapFileName, kNodesFileName, kGraphFileName};
  for (const auto& [name, entry] : files.items()) {
    const std::string where = source_name + " files \"" + name + "\"";
    if (!expected.contains(name)) throw DataError(where + ": not a file of a map bundle");
    BundleFileInfo f;
    f.name = name;
    f.size = Unsigned(entry, "size", where);
    f.sha256 = Text(entry, "sha256", where);
    if (!IsLowerHex64(f.sha256)) throw DataError(where + ": sha256 is not 64 lower-case hex digits");
    m.files.push_back(f);
  }
  for (const std::string& name : expected) {
    if (std::none_of(m.files.begin(), m.files.end(), [&](const BundleFileInfo& f) { return f.name == name; })) {
      throw DataError(source_name + ": \"files\" does not list " + name);
    }
  }
  return m;
}

}  // namespace evermap::map::internal
