// manifest.json of a map bundle (map_bundle.h): JSON text <-> BundleManifest.
// Internal to the map module.
#pragma once

#include <string>
#include <string_view>

#include "evermap/map/map_bundle.h"

namespace evermap::map::internal {

inline constexpr const char* kManifestName = "manifest.json";
inline constexpr const char* kMapFileName = "map.evmm";
inline constexpr const char* kNodesFileName = "nodes.evmn";
inline constexpr const char* kGraphFileName = "graph.graph";
// manifest.json is small; anything larger is not one.
inline constexpr uint64_t kMaxManifestBytes = 1 << 20;

std::string FormatManifest(const BundleManifest& manifest);
// DataError "<source_name>: ..." naming the field and the expected form
// for: invalid JSON, duplicate or unknown fields, missing or mistyped
// fields, a format version outside 1..kBundleFormatVersion, created_by
// texts that are empty, longer than 200 bytes or not printable ASCII, a
// saved_utc that is not "YYYY-MM-DDTHH:MM:SS[.fff]Z" (a real UTC time),
// counts above 2^40, file sizes above 16 GiB, a sha256 that is not 64
// lower-case hex digits, or a file list other than exactly map.evmm,
// nodes.evmn and graph.graph.
BundleManifest ParseManifest(std::string_view text, const std::string& source_name);
// True if `text` is a JSON object whose "format" is that of a map bundle
// (nothing else is checked: a damaged bundle is still a bundle).
bool IsBundleManifest(std::string_view text);

}  // namespace evermap::map::internal
