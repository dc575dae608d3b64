// The map bundle: a HybridMap on disk as a `<name>.evmap/` directory
// (architecture.md, "Map bundle").
//
//   manifest.json  format version, creation info, counts, size + SHA-256 of
//                  every other file
//   graph.graph    the pose graph in MRPT's text format (VERTEX2 / EDGE2),
//                  for MRPT tools; informative only, map.evmm is authoritative
//   nodes.evmn     core container, one "NODE" chunk per node: id, created,
//                  static view, adaptive view (memory, ids, features, next id),
//                  day records
//   map.evmm       core container: memory options, applied days, teach
//                  source, created, the pose graph with edge kinds and
//                  information matrices
//
// Saving writes every file into the sibling directory `<bundle>.tmp-<pid>`,
// fsyncs the files and the directory, then swaps: an existing bundle is
// renamed to `<bundle>.old-<pid>`, the temporary directory is renamed to
// `<bundle>`, the old one is removed. A save killed at any point leaves either
// the previous bundle at `<bundle>` or, only in the instant between the two
// renames, at `<bundle>.old-<pid>`; LoadBundle then loads that sibling (see
// LoadBundle). Loading reads every file fully, checks sizes and SHA-256
// against the manifest, decodes into a temporary map, runs
// HybridMap::Validate() and only then returns.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "evermap/map/hybrid_map.h"

namespace evermap::map {

// Version of the bundle layout written by SaveBundle (manifest "format_version").
inline constexpr int kBundleFormatVersion = 1;

// Creation info recorded in the manifest.
struct BundleCreationInfo {
  std::string software = "evermap";  // program that wrote the bundle
  std::string version = "0.1.0";     // its version string
};

// Writes `map` to `bundle_dir` (a directory, conventionally `*.evmap`),
// atomically replacing any bundle already there. Validates the map first
// (DataError naming the violated invariant). IoError if the parent directory
// is missing or not writable; on any failure the previous bundle is
// untouched and the temporary directory is removed.
void SaveBundle(const HybridMap& map, const std::string& bundle_dir);
void SaveBundle(const HybridMap& map, const std::string& bundle_dir,
                const BundleCreationInfo& info);

// Reads and fully verifies a bundle. IoError naming the file if a file is
// missing or unreadable; DataError naming the file (and the entry or byte
// offset where known) for any size/checksum mismatch, malformed content or
// violated map invariant. If `bundle_dir` does not exist but exactly one
// `<bundle_dir>.old-<pid>` sibling does (a save killed between its two
// renames), that sibling is loaded instead (and left where it is; the next
// SaveBundle cleans it up).
HybridMap LoadBundle(const std::string& bundle_dir);

// The directory LoadBundle(bundle_dir) reads: `bundle_dir` itself, or the
// one `<bundle_dir>.old-<pid>` sibling left by a save killed between its
// renames. IoError if there is neither (or several such siblings).
std::string LocateBundle(const std::string& bundle_dir);

// One file of a bundle as recorded in its manifest.
struct BundleFileInfo {
  std::string name;    // file name inside the bundle
  uint64_t size = 0;   // bytes
  std::string sha256;  // lower-case hex
  friend bool operator==(const BundleFileInfo&, const BundleFileInfo&) = default;
};

// The parsed manifest.json, for `map info`.
struct BundleManifest {
  int format_version = kBundleFormatVersion;
  BundleCreationInfo creator;
  std::string saved_utc;  // when SaveBundle wrote it, ISO 8601
  uint64_t nodes = 0;
  uint64_t edges = 0;
  uint64_t applied_days = 0;
  uint64_t ltm_features = 0;  // over all nodes
  uint64_t stm_features = 0;
  std::vector<BundleFileInfo> files;  // map.evmm, nodes.evmn, graph.graph
};

// Reads and checks only the manifest of the bundle at LocateBundle(bundle_dir)
// (not the files it lists). IoError / DataError naming manifest.json.
BundleManifest ReadBundleManifest(const std::string& bundle_dir);

// Test hook (not for production code): when set to k > 0, SaveBundle raises
// SIGKILL on its own process right after completing step k of the save:
//   1 temporary directory created, 2 map.evmm written, 3 nodes.evmn written,
//   4 graph.graph written, 5 manifest.json written + directory synced,
//   6 old bundle renamed aside, 7 new bundle renamed into place,
//   8 old bundle removed.
// Used by the kill-mid-save tests in a forked child; 0 (default) disables it.
void SetSaveBundleKillStepForTesting(int step);

}  // namespace evermap::map
