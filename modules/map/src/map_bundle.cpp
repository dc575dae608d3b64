// Saving and loading the map bundle (see map_bundle.h for the layout and the
// crash-safety argument).
#include "evermap/map/map_bundle.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <system_error>

#include "evermap/core/atomic_file.h"
#include "evermap/core/container.h"
#include "evermap/core/error.h"
#include "evermap/core/sha256.h"
#include "evermap/core/time.h"
#include "evermap/map/graph_file.h"
#include "manifest.h"
#include "node_codec.h"

namespace evermap::map {
namespace {

namespace fs = std::filesystem;
using internal::kGraphFileName;
using internal::kManifestName;
using internal::kMapFileName;
using internal::kNodesFileName;

std::atomic<int> g_kill_step{0};

void Step(int step) {
  if (g_kill_step.load() == step) ::raise(SIGKILL);
}

// The bundle path without trailing separators ("a.evmap/" -> "a.evmap").
fs::path Normalise(const std::string& bundle_dir) {
  if (bundle_dir.empty()) throw UsageError("map bundle path is empty");
  std::string s = bundle_dir;
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return fs::path(s);
}

fs::path Sibling(const fs::path& bundle, const std::string& suffix) {
  return fs::path(bundle.string() + suffix);
}

void FsyncDirectory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw IoError(ErrnoMessage("cannot open directory " + dir.string(), errno));
  const int rc = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  if (rc != 0) throw IoError(ErrnoMessage("cannot sync directory " + dir.string(), saved));
}

void Rename(const fs::path& from, const fs::path& to) {
  if (::rename(from.c_str(), to.c_str()) != 0) {
    throw IoError(ErrnoMessage("cannot rename " + from.string() + " to " + to.string(), errno));
  }
}

bool ProcessAlive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

// Siblings "<bundle><marker><digits>" (marker ".old-" or ".tmp-").
std::vector<std::pair<fs::path, long>> Siblings(const fs::path& bundle, const std::string& marker) {
  std::vector<std::pair<fs::path, long>> out;
  const fs::path parent = bundle.parent_path().empty() ? fs::path(".") : bundle.parent_path();
  const std::string prefix = bundle.filename().string() + marker;
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
    out.emplace_back(bundle.parent_path() / name, std::stol(digits));
  }
  return out;
}

// A file of the bundle, serialized and hashed.
struct Written {
  std::string name;
  std::vector<uint8_t> bytes;
};

void WriteInto(const fs::path& dir, const Written& file, BundleManifest& manifest) {
  WriteFileAtomically((dir / file.name).string(), file.bytes);
  manifest.files.push_back({file.name, file.bytes.size(), Sha256Hex(file.bytes)});
}

Ticks NowTicks() {
  const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
  return kUnixEpochTicks + std::chrono::duration_cast<std::chrono::nanoseconds>(since_epoch).count() / 100;
}

const BundleFileInfo& Listed(const BundleManifest& manifest, const std::string& name) {
  for (const BundleFileInfo& f : manifest.files) {
    if (f.name == name) return f;
  }
  throw DataError(name + " is not listed in the manifest");  // ParseManifest guarantees it is
}

// Reads one listed file fully and checks its size against the manifest.
std::vector<uint8_t> ReadSized(const fs::path& dir, const BundleManifest& manifest, const std::string& name) {
  const BundleFileInfo& info = Listed(manifest, name);
  const std::string path = (dir / name).string();
  // ReadFileBytes throws IoError if missing, DataError if larger than listed.
  std::vector<uint8_t> bytes = ReadFileBytes(path, info.size);
  if (bytes.size() != info.size) {
    throw DataError(path + ": truncated: " + std::to_string(bytes.size()) + " bytes, " +
                    (dir / kManifestName).string() + " lists " + std::to_string(info.size));
  }
  return bytes;
}

void CheckSha(const fs::path& dir, const BundleManifest& manifest, const std::string& name, const std::string& sha) {
  const BundleFileInfo& info = Listed(manifest, name);
  if (sha != info.sha256) {
    throw DataError((dir / name).string() + ": SHA-256 mismatch: the file has " + sha + ", " +
                    (dir / kManifestName).string() + " lists " + info.sha256 +
                    " (the file or the manifest is corrupt)");
  }
}

std::vector<uint8_t> ReadVerified(const fs::path& dir, const BundleManifest& manifest, const std::string& name) {
  std::vector<uint8_t> bytes = ReadSized(dir, manifest, name);
  CheckSha(dir, manifest, name, Sha256Hex(bytes));
  return bytes;
}

BundleManifest ReadManifestIn(const fs::path& dir) {
  const std::string path = (dir / kManifestName).string();
  const std::vector<uint8_t> bytes = ReadFileBytes(path, internal::kMaxManifestBytes);
  return internal::ParseManifest(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                                 path);
}

void CountFeatures(const HybridMap& map, BundleManifest& m) {
  m.ltm_features = m.stm_features = 0;
  for (const auto& [id, node] : map.nodes) {
    m.ltm_features += node.adaptive.memory().Count(memory::Store::kLongTerm);
    m.stm_features += node.adaptive.memory().Count(memory::Store::kShortTerm);
  }
}

void CheckCount(const std::string& what, uint64_t manifest_value, uint64_t actual, const fs::path& dir) {
  if (manifest_value != actual) {
    throw DataError((dir / kManifestName).string() + ": counts." + what + " = " + std::to_string(manifest_value) +
                    " but the bundle holds " + std::to_string(actual));
  }
}

}  // namespace

void SetSaveBundleKillStepForTesting(int step) { g_kill_step.store(step); }

void SaveBundle(const HybridMap& map, const std::string& bundle_dir) {
  SaveBundle(map, bundle_dir, BundleCreationInfo{});
}

void SaveBundle(const HybridMap& map, const std::string& bundle_dir, const BundleCreationInfo& info) {
  const fs::path bundle = Normalise(bundle_dir);
  if (auto problem = map.Validate()) throw DataError("cannot save " + bundle.string() + ": invalid map: " + *problem);
  const fs::path parent = bundle.parent_path().empty() ? fs::path(".") : bundle.parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) {
    throw IoError("cannot save " + bundle.string() + ": directory " + parent.string() + " does not exist");
  }
  const bool replacing = fs::exists(fs::symlink_status(bundle, ec));
  if (replacing) {
    // Never replace something that is not a bundle (e.g. `-o $HOME` by mistake).
    const bool empty_dir = fs::is_directory(bundle, ec) && fs::is_empty(bundle, ec);
    if (!fs::is_directory(fs::symlink_status(bundle, ec)) ||
        (!empty_dir && !fs::exists(bundle / kManifestName, ec))) {
      throw IoError("cannot save " + bundle.string() + ": it exists and is not a map bundle (no " +
                    std::string(kManifestName) + "); refusing to replace it");
    }
  }

  const std::string pid = std::to_string(::getpid());
  const fs::path tmp = Sibling(bundle, ".tmp-" + pid);
  const fs::path old = Sibling(bundle, ".old-" + pid);
  fs::remove_all(tmp, ec);  // a leftover of an earlier process with our pid
  if (!fs::create_directory(tmp, ec)) {
    throw IoError("cannot create " + tmp.string() + ": " + ec.message());
  }
  bool moved_old_aside = false;
  try {
    Step(1);
    BundleManifest manifest;
    manifest.creator = info;
    manifest.saved_utc = FormatIsoUtc(NowTicks());
    manifest.nodes = map.nodes.size();
    manifest.edges = map.graph.edges.size();
    manifest.applied_days = map.applied_days.size();
    CountFeatures(map, manifest);

    WriteInto(tmp, {kMapFileName, internal::EncodeMapInfo(map).Serialize()}, manifest);
    Step(2);
    WriteInto(tmp, {kNodesFileName, internal::EncodeNodes(map).Serialize()}, manifest);
    Step(3);
    const std::string graph_text = FormatGraphText(map.graph);
    WriteInto(tmp, {kGraphFileName, std::vector<uint8_t>(graph_text.begin(), graph_text.end())}, manifest);
    Step(4);
    WriteFileAtomically((tmp / kManifestName).string(), internal::FormatManifest(manifest));
    FsyncDirectory(tmp);
    Step(5);

    // The swap. Between the two renames only `old` holds a bundle; LoadBundle
    // falls back to it (LocateBundle).
    if (replacing) {
      fs::remove_all(old, ec);
      Rename(bundle, old);
      moved_old_aside = true;
      Step(6);
    }
    Rename(tmp, bundle);
    FsyncDirectory(parent);
    Step(7);
  } catch (...) {
    if (moved_old_aside && !fs::exists(bundle, ec)) ::rename(old.c_str(), bundle.c_str());
    fs::remove_all(tmp, ec);
    throw;
  }
  if (moved_old_aside) {
    fs::remove_all(old, ec);
    Step(8);
  }
  // Leftovers of earlier saves that were killed: superseded now.
  for (const auto& [path, other_pid] : Siblings(bundle, ".old-")) fs::remove_all(path, ec);
  for (const auto& [path, other_pid] : Siblings(bundle, ".tmp-")) {
    if (!ProcessAlive(other_pid)) fs::remove_all(path, ec);
  }
}

std::string LocateBundle(const std::string& bundle_dir) {
  const fs::path bundle = Normalise(bundle_dir);
  std::error_code ec;
  if (fs::exists(fs::symlink_status(bundle, ec))) {
    if (!fs::is_directory(bundle, ec)) throw IoError(bundle.string() + ": not a map bundle directory");
    return bundle.string();
  }
  const auto olds = Siblings(bundle, ".old-");
  if (olds.size() == 1 && fs::is_directory(olds[0].first, ec)) return olds[0].first.string();
  if (olds.empty()) throw IoError(bundle.string() + ": no such map bundle");
  std::string list;
  for (const auto& [path, pid] : olds) list += " " + path.string();
  throw IoError(bundle.string() + ": no such map bundle, but several interrupted saves left:" + list);
}

BundleManifest ReadBundleManifest(const std::string& bundle_dir) {
  return ReadManifestIn(fs::path(LocateBundle(bundle_dir)));
}

HybridMap LoadBundle(const std::string& bundle_dir) {
  const fs::path dir(LocateBundle(bundle_dir));
  const BundleManifest manifest = ReadManifestIn(dir);

  HybridMap map;
  {
    std::vector<uint8_t> bytes = ReadVerified(dir, manifest, kMapFileName);
    const Container c = Container::Parse(std::move(bytes), (dir / kMapFileName).string(), internal::kMapKind,
                                         internal::kMapVersion);
    internal::DecodeMapInfo(c, map);
  }
  {
    // Decoding the node table (the bulk of the bundle) runs on several
    // threads (node_codec.cpp); the checksum is verified before it starts.
    std::vector<uint8_t> bytes = ReadVerified(dir, manifest, kNodesFileName);
    const Container c = Container::Parse(std::move(bytes), (dir / kNodesFileName).string(),
                                         internal::kNodesKind, internal::kNodesVersion);
    internal::DecodeNodes(c, map);
  }
  {
    const std::vector<uint8_t> bytes = ReadVerified(dir, manifest, kGraphFileName);
    const std::string path = (dir / kGraphFileName).string();
    const PoseGraph graph = ParseGraphText(std::string(bytes.begin(), bytes.end()), path);
    // The .graph copy is informative but must describe the same graph.
    const bool same_nodes = std::equal(graph.poses.begin(), graph.poses.end(), map.graph.poses.begin(),
                                       map.graph.poses.end(),
                                       [](const auto& a, const auto& b) { return a.first == b.first; });
    if (!same_nodes || graph.edges.size() != map.graph.edges.size() ||
        (!graph.poses.empty() && graph.root != map.graph.root)) {
      throw DataError(path + ": does not describe the pose graph of " + (dir / kMapFileName).string());
    }
  }
  if (auto problem = CheckPoseGraph(map.graph)) {
    throw DataError((dir / kMapFileName).string() + ": invalid pose graph: " + *problem);
  }
  if (auto problem = map.Validate()) throw DataError(dir.string() + ": invalid map: " + *problem);
  BundleManifest actual;
  CountFeatures(map, actual);
  CheckCount("nodes", manifest.nodes, map.nodes.size(), dir);
  CheckCount("edges", manifest.edges, map.graph.edges.size(), dir);
  CheckCount("applied_days", manifest.applied_days, map.applied_days.size(), dir);
  CheckCount("ltm_features", manifest.ltm_features, actual.ltm_features, dir);
  CheckCount("stm_features", manifest.stm_features, actual.stm_features, dir);
  return map;
}

}  // namespace evermap::map
