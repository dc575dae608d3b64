#include "manifest.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <initializer_list>
#include <set>
#include <utility>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/core/options.h"
#include "evermap/core/text.h"
#include "evermap/core/time.h"

namespace evermap::map::internal {
namespace {

using nlohmann::json;

constexpr const char* kFormatName = "evermap map bundle";
// Bounds of the manifest's fields (a manifest is written by SaveBundle;
// anything outside them is damage, not a bundle).
constexpr size_t kMaxCreatorTextBytes = 200;
constexpr uint64_t kMaxCount = uint64_t{1} << 40;
constexpr uint64_t kMaxListedFileBytes = uint64_t{16} << 30;  // Container::kDefaultMaxFileBytes
constexpr const char* kUtcForm = "an ISO-8601 UTC time YYYY-MM-DDTHH:MM:SS[.fff]Z, e.g. 2026-11-03T10:00:00.000Z";

const json& Field(const json& object, const char* key, const std::string& where) {
  if (!object.is_object() || !object.contains(key)) {
    throw DataError(where + ": missing field \"" + key + "\"");
  }
  return object.at(key);
}

// Every field of `object` must be one of `known` (a manifest has no
// optional fields: an unknown one is damage or a newer format).
void ExpectOnly(const json& object, std::initializer_list<std::string_view> known, const std::string& where) {
  if (!object.is_object()) throw DataError(where + ": must be a JSON object");
  for (const auto& [key, value] : object.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      throw DataError(where + ": unknown field \"" + ShownText(key) + "\"");
    }
  }
}

uint64_t Unsigned(const json& object, const char* key, const std::string& where, uint64_t max = kMaxCount) {
  const json& v = Field(object, key, where);
  if (!v.is_number_unsigned() || v.get<uint64_t>() > max) {
    throw DataError(where + ": field \"" + key + "\" = " + ShownText(v.dump()) +
                    ": expected a non-negative integer <= " + std::to_string(max));
  }
  return v.get<uint64_t>();
}

std::string Text(const json& object, const char* key, const std::string& where) {
  const json& v = Field(object, key, where);
  if (!v.is_string()) throw DataError(where + ": field \"" + key + "\" must be a string");
  return v.get<std::string>();
}

// A non-empty printable ASCII text of at most kMaxCreatorTextBytes bytes.
std::string Label(const json& object, const char* key, const std::string& where) {
  std::string text = Text(object, key, where);
  const bool printable = std::all_of(text.begin(), text.end(), [](char c) { return c >= 0x20 && c < 0x7f; });
  if (text.empty() || text.size() > kMaxCreatorTextBytes || !printable) {
    throw DataError(where + ": field \"" + key + "\" = " + config::QuoteValue(text) +
                    ": expected 1.." + std::to_string(kMaxCreatorTextBytes) + " printable ASCII characters");
  }
  return text;
}

bool IsDigits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// "YYYY-MM-DDTHH:MM:SS[.f..]Z" and a real calendar time (ParseIsoUtc).
bool IsUtcTimestamp(const std::string& s) {
  if (s.size() < 20 || s[4] != '-' || s[7] != '-' || s[10] != 'T' || s[13] != ':' || s[16] != ':' ||
      s.back() != 'Z') {
    return false;
  }
  const std::string_view v(s);
  for (const auto& [pos, n] : {std::pair<size_t, size_t>{0, 4}, {5, 2}, {8, 2}, {11, 2}, {14, 2}, {17, 2}}) {
    if (!IsDigits(v.substr(pos, n))) return false;
  }
  const std::string_view fraction = v.substr(19, v.size() - 20);
  if (!fraction.empty() && (fraction.size() < 2 || fraction[0] != '.' || !IsDigits(fraction.substr(1)))) return false;
  try {
    ParseIsoUtc(s);
  } catch (const Error&) {
    return false;  // not a calendar date, or hour/minute/second out of range
  }
  return true;
}

bool IsLowerHex64(const std::string& s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

// nlohmann keeps the last of duplicate keys silently; a manifest has none.
json ParseStrictJson(std::string_view text, const std::string& source_name) {
  std::vector<std::set<std::string>> keys;  // one set per open object
  std::string duplicate;
  const json::parser_callback_t check = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) keys.emplace_back();
    if (event == json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
    if (event == json::parse_event_t::key && !keys.empty() && !keys.back().insert(parsed.get<std::string>()).second &&
        duplicate.empty()) {
      duplicate = parsed.get<std::string>();
    }
    return true;
  };
  json j;
  try {
    j = json::parse(text.begin(), text.end(), check);
  } catch (const json::exception& e) {
    throw DataError(source_name + ": not valid JSON: " + ShownText(e.what()));
  }
  if (!duplicate.empty()) throw DataError(source_name + ": duplicate field \"" + ShownText(duplicate) + "\"");
  return j;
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
  const json j = ParseStrictJson(text, source_name);
  if (!j.is_object()) throw DataError(source_name + ": not a JSON object");
  if (Text(j, "format", source_name) != kFormatName) {
    throw DataError(source_name + ": \"format\" is not \"" + std::string(kFormatName) + "\"");
  }
  ExpectOnly(j, {"format", "format_version", "created_by", "saved_utc", "counts", "files"}, source_name);
  BundleManifest m;
  const uint64_t version = Unsigned(j, "format_version", source_name);
  if (version < 1 || version > static_cast<uint64_t>(kBundleFormatVersion)) {
    throw DataError(source_name + ": format_version " + std::to_string(version) +
                    " is not supported (this evermap reads 1.." + std::to_string(kBundleFormatVersion) + ")");
  }
  m.format_version = static_cast<int>(version);
  const std::string creator_where = source_name + " created_by";
  const json& creator = Field(j, "created_by", source_name);
  ExpectOnly(creator, {"software", "version"}, creator_where);
  m.creator.software = Label(creator, "software", creator_where);
  m.creator.version = Label(creator, "version", creator_where);
  m.saved_utc = Text(j, "saved_utc", source_name);
  if (!IsUtcTimestamp(m.saved_utc)) {
    throw DataError(source_name + ": field \"saved_utc\" = " + config::QuoteValue(m.saved_utc) + ": expected " +
                    kUtcForm);
  }
  const json& counts = Field(j, "counts", source_name);
  const std::string counts_where = source_name + " counts";
  ExpectOnly(counts, {"nodes", "edges", "applied_days", "ltm_features", "stm_features"}, counts_where);
  m.nodes = Unsigned(counts, "nodes", counts_where);
  m.edges = Unsigned(counts, "edges", counts_where);
  m.applied_days = Unsigned(counts, "applied_days", counts_where);
  m.ltm_features = Unsigned(counts, "ltm_features", counts_where);
  m.stm_features = Unsigned(counts, "stm_features", counts_where);

  const json& files = Field(j, "files", source_name);
  if (!files.is_object()) throw DataError(source_name + ": \"files\" must be an object");
  const std::set<std::string> expected = {kMapFileName, kNodesFileName, kGraphFileName};
  for (const auto& [name, entry] : files.items()) {
    const std::string where = source_name + " files \"" + ShownText(name) + "\"";
    if (!expected.contains(name)) throw DataError(where + ": not a file of a map bundle");
    ExpectOnly(entry, {"size", "sha256"}, where);
    BundleFileInfo f;
    f.name = name;
    f.size = Unsigned(entry, "size", where, kMaxListedFileBytes);
    f.sha256 = Text(entry, "sha256", where);
    if (!IsLowerHex64(f.sha256)) {
      throw DataError(where + ": sha256 = " + config::QuoteValue(f.sha256) + ": expected 64 lower-case hex digits");
    }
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
