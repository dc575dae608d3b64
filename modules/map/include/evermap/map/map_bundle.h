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
//
// What a save replaces (output_policy.h, rule 5): only nothing, an empty
// directory or an evermap bundle (its manifest.json says "format": "evermap
// map bundle"); anything else is an IoError naming what is in it. Files and
// folders in a bundle that are not part of the format (a user's NOTES.txt)
// are kept: they are hard-linked (or, where links are impossible, copied)
// into the new version before the swap, so no save ever deletes them.
//
// Writers and readers: a command that updates a bundle holds LockBundle() for
// the whole load-modify-save, so a second writer fails (or waits with
// --wait) instead of silently overwriting the first one's update. Readers
// take no lock; SaveBundle never changes a published directory's files, it
// renames a complete new directory into place.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "evermap/core/file_lock.h"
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

// True if `dir` is a directory holding a manifest.json whose "format" is
// that of an evermap map bundle (the rest of the bundle is not checked).
bool IsBundleDirectory(const std::string& dir);

// IoError unless SaveBundle may write `bundle_dir`: nothing there, an empty
// directory or an evermap bundle. The message lists (up to ten of) the
// entries of a directory that is not a bundle, e.g.
//   "cannot save web: it is a directory that is not an evermap map bundle
//    (it holds index.html, manifest.json; its manifest.json is not an evermap
//    manifest); refusing to replace it"
// SaveBundle checks this itself; `map build` also calls it before teaching.
void CheckBundleReplaceable(const std::string& bundle_dir);

// The lock file of a bundle, "<bundle>.lock" beside it (not inside: the
// bundle directory is replaced by every save).
std::string BundleLockPath(const std::string& bundle_dir);

// Locks a bundle for an update (core/file_lock.h). LockedError
// "<bundle> is locked by PID N since T ..." when another writer holds it
// and !options.wait.
FileLock LockBundle(const std::string& bundle_dir, const FileLockOptions& options = {});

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
// The same with another signal (e.g. SIGTERM, for the cleanup of
// core/signal_cleanup.h: during steps 6-8 the signal is deferred until the
// swap is complete).
void SetSaveBundleSignalStepForTesting(int step, int signo);

}  // namespace evermap::map
