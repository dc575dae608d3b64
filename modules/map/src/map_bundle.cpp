// Saving and loading the map bundle (see map_bundle.h for the layout and the
// crash-safety argument).
#include "evermap/map/map_bundle.h"

#include <fcntl.h>
#include <stdio.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <optional>
#include <set>
#include <system_error>

#include "evermap/core/atomic_file.h"
#include "evermap/core/container.h"
#include "evermap/core/error.h"
#include "evermap/core/sha256.h"
#include "evermap/core/signal_cleanup.h"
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
std::atomic<int> g_kill_signal{SIGKILL};

void Step(int step) {
  if (g_kill_step.load() == step) ::raise(g_kill_signal.load());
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

bool IsFormatFile(const std::string& name) {
  static const std::set<std::string> kNames = {kManifestName, kMapFileName, kNodesFileName, kGraphFileName};
  return kNames.contains(name);
}

// Files and folders of `bundle` that are not part of the format go into the
// new version `tmp` too: hard links where possible (cheap, same file system),
// copies otherwise. Nothing of the old bundle is changed.
void KeepUnknownFiles(const fs::path& bundle, const fs::path& tmp) {
  std::error_code ec;
  for (fs::directory_iterator it(bundle, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (IsFormatFile(name)) continue;
    const fs::path to = tmp / name;
    std::error_code copy_ec;
    fs::copy(it->path(), to,
             fs::copy_options::recursive | fs::copy_options::copy_symlinks | fs::copy_options::create_hard_links,
             copy_ec);
    if (copy_ec) {
      std::error_code ignored;
      fs::remove_all(to, ignored);
      copy_ec.clear();
      fs::copy(it->path(), to, fs::copy_options::recursive | fs::copy_options::copy_symlinks, copy_ec);
    }
    if (copy_ec) {
      throw IoError("cannot save " + bundle.string() + ": cannot keep " + it->path().string() +
                    " (not a file of the bundle format) in the new version: " + copy_ec.message() +
                    "; the bundle is unchanged");
    }
  }
  if (ec) throw IoError("cannot save " + bundle.string() + ": cannot list it: " + ec.message());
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

bool SameInode(int fd, const fs::path& path) {
  struct stat a {}, b {};
  return ::fstat(fd, &a) == 0 && ::stat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

// One version of a bundle: the files of its directory opened together. A
// published bundle directory never changes (saves rename a new one into
// place), and an open file stays readable after it is renamed away or
// unlinked, so what is read is one complete version even while a save
// replaces the bundle. Opening is retried when a save removed the directory
// or its files in the middle of it.
class OpenedBundle {
 public:
  explicit OpenedBundle(const std::string& bundle_dir) {
    constexpr int kAttempts = 5;
    for (int attempt = 1;; ++attempt) {
      dir_ = fs::path(LocateBundle(bundle_dir));
      if (TryOpen() || attempt == kAttempts) return;
      CloseAll();
    }
  }
  ~OpenedBundle() { CloseAll(); }
  OpenedBundle(const OpenedBundle&) = delete;
  OpenedBundle& operator=(const OpenedBundle&) = delete;

  const fs::path& dir() const { return dir_; }
  // The open file; IoError "cannot open <dir>/<name>: <reason>" if it could
  // not be opened (reported when it is read, in the order of the checks),
  // "<dir>: has no manifest.json, expected a map bundle directory (*.evmap)"
  // for a directory that is not a bundle.
  int fd(const std::string& name) const {
    const size_t i = Index(name);
    if (fds_[i] < 0 && name == kManifestName && errors_[i] == ENOENT) {
      throw IoError(dir_.string() + ": has no " + kManifestName + ", expected a map bundle directory (*.evmap)");
    }
    if (fds_[i] < 0) throw IoError(ErrnoMessage("cannot open " + (dir_ / name).string(), errors_[i]));
    return fds_[i];
  }

 private:
  static constexpr const char* kNames[4] = {kManifestName, kMapFileName, kNodesFileName, kGraphFileName};

  static size_t Index(const std::string& name) {
    for (size_t i = 0; i < 4; ++i) {
      if (name == kNames[i]) return i;
    }
    throw UsageError("not a file of a map bundle: " + name);
  }

  // False if a save replaced the directory while it was being opened.
  bool TryOpen() {
    const int dir_fd = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir_fd < 0) {
      if (errno == ENOENT) return false;
      errors_.fill(errno);
      return true;
    }
    bool missing = false;
    for (size_t i = 0; i < 4; ++i) {
      fds_[i] = ::openat(dir_fd, kNames[i], O_RDONLY | O_CLOEXEC);
      errors_[i] = fds_[i] < 0 ? errno : 0;
      missing = missing || errors_[i] == ENOENT;
    }
    const bool replaced = missing && !SameInode(dir_fd, dir_);
    ::close(dir_fd);
    return !replaced;
  }

  void CloseAll() {
    for (int& fd : fds_) {
      if (fd >= 0) ::close(fd);
      fd = -1;
    }
  }

  fs::path dir_;
  std::array<int, 4> fds_ = {-1, -1, -1, -1};
  std::array<int, 4> errors_ = {ENOENT, ENOENT, ENOENT, ENOENT};
};

// Reads one listed file fully and checks its size against the manifest.
std::vector<uint8_t> ReadSized(const OpenedBundle& bundle, const BundleManifest& manifest, const std::string& name) {
  const fs::path& dir = bundle.dir();
  const BundleFileInfo& info = Listed(manifest, name);
  const std::string path = (dir / name).string();
  // IoError if missing, DataError if larger than listed.
  std::vector<uint8_t> bytes = ReadOpenFile(bundle.fd(name), path, info.size);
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

std::vector<uint8_t> ReadVerified(const OpenedBundle& bundle, const BundleManifest& manifest,
                                  const std::string& name) {
  std::vector<uint8_t> bytes = ReadSized(bundle, manifest, name);
  CheckSha(bundle.dir(), manifest, name, Sha256Hex(bytes));
  return bytes;
}

BundleManifest ReadManifestIn(const OpenedBundle& bundle) {
  const std::string path = (bundle.dir() / kManifestName).string();
  const std::vector<uint8_t> bytes = ReadOpenFile(bundle.fd(kManifestName), path, internal::kMaxManifestBytes);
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

void SetSaveBundleKillStepForTesting(int step) { SetSaveBundleSignalStepForTesting(step, SIGKILL); }

void SetSaveBundleSignalStepForTesting(int step, int signo) {
  g_kill_signal.store(signo);
  g_kill_step.store(step);
}

bool IsBundleDirectory(const std::string& dir) {
  std::error_code ec;
  const fs::path manifest = fs::path(dir) / kManifestName;
  if (!fs::is_directory(dir, ec) || !fs::is_regular_file(manifest, ec)) return false;
  try {
    const std::vector<uint8_t> bytes = ReadFileBytes(manifest.string(), internal::kMaxManifestBytes);
    return internal::IsBundleManifest(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  } catch (const Error&) {
    return false;
  }
}

void CheckBundleReplaceable(const std::string& bundle_dir) {
  const fs::path bundle = Normalise(bundle_dir);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(bundle, ec);
  if (!fs::exists(st)) return;
  const std::string refusal = "; refusing to replace it";
  if (fs::is_symlink(st)) throw IoError("cannot save " + bundle.string() + ": it is a symbolic link" + refusal);
  if (!fs::is_directory(st)) {
    throw IoError("cannot save " + bundle.string() + ": it exists and is not a directory" + refusal);
  }
  if (fs::is_empty(bundle, ec) || IsBundleDirectory(bundle.string())) return;
  std::vector<std::string> names;
  for (fs::directory_iterator it(bundle, ec), end; !ec && it != end; it.increment(ec)) {
    names.push_back(it->path().filename().string());
  }
  std::sort(names.begin(), names.end());
  std::string list;
  for (size_t i = 0; i < names.size() && i < 10; ++i) list += (i == 0 ? "" : ", ") + names[i];
  if (names.size() > 10) list += " and " + std::to_string(names.size() - 10) + " more";
  const bool has_manifest = std::find(names.begin(), names.end(), kManifestName) != names.end();
  throw IoError("cannot save " + bundle.string() + ": it is a directory that is not an evermap map bundle (it holds " +
                list + (has_manifest ? "; its manifest.json is not an evermap manifest" : "") + ")" + refusal);
}

std::string BundleLockPath(const std::string& bundle_dir) { return Normalise(bundle_dir).string() + ".lock"; }

FileLock LockBundle(const std::string& bundle_dir, const FileLockOptions& options) {
  const fs::path bundle = Normalise(bundle_dir);
  const fs::path parent = bundle.parent_path().empty() ? fs::path(".") : bundle.parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) {
    throw IoError("cannot save " + bundle.string() + ": directory " + parent.string() + " does not exist");
  }
  return FileLock(BundleLockPath(bundle_dir), bundle.string(), options);
}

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
  // Never replace something that is not a bundle (e.g. `-o $HOME` by mistake).
  CheckBundleReplaceable(bundle.string());
  const bool replacing = fs::exists(fs::symlink_status(bundle, ec));

  const std::string pid = std::to_string(::getpid());
  const fs::path tmp = Sibling(bundle, ".tmp-" + pid);
  const fs::path old = Sibling(bundle, ".old-" + pid);
  fs::remove_all(tmp, ec);  // a leftover of an earlier process with our pid
  TempPathGuard tmp_guard;  // SIGINT/SIGTERM remove `tmp` (signal_cleanup.h)
  {
    const CriticalSection no_exit_here;
    if (!fs::create_directory(tmp, ec)) {
      throw IoError("cannot create " + tmp.string() + ": " + ec.message());
    }
    tmp_guard = TempPathGuard(tmp.string(), TempPathGuard::Kind::kDirectory);
  }
  bool moved_old_aside = false;
  bool exchanged = false;  // tmp now holds the old version
  // A signal during the swap takes effect once the swap (or its undoing) is
  // complete, so the two renames are never separated by the exit.
  std::optional<CriticalSection> swapping;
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
    if (replacing) KeepUnknownFiles(bundle, tmp);
    const std::string manifest_text = internal::FormatManifest(manifest);
    // What is written must pass its own reader (a bad creator text, say,
    // stops the save here instead of making an unreadable bundle).
    internal::ParseManifest(manifest_text, (fs::path(bundle_dir) / kManifestName).string());
    WriteFileAtomically((tmp / kManifestName).string(), manifest_text);
    FsyncDirectory(tmp);
    Step(5);

    // The swap. Where the file system can exchange two paths atomically
    // (renameat2 RENAME_EXCHANGE: ext4, xfs, btrfs, tmpfs) the bundle path
    // names the old or the new version at every instant and `tmp` is left
    // with the old one. Elsewhere two renames: between them only `old`
    // holds a bundle, and LoadBundle falls back to it (LocateBundle).
    swapping.emplace();
    if (replacing) {
      Step(6);
      if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, bundle.c_str(), RENAME_EXCHANGE) == 0) {
        exchanged = true;
      } else if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) {
        throw IoError(ErrnoMessage("cannot exchange " + tmp.string() + " and " + bundle.string(), errno));
      } else {
        fs::remove_all(old, ec);
        Rename(bundle, old);
        moved_old_aside = true;
      }
    }
    if (!exchanged) {
      Rename(tmp, bundle);
      tmp_guard.Release();
    }
    FsyncDirectory(parent);
    Step(7);
  } catch (...) {
    if (moved_old_aside && !fs::exists(bundle, ec)) ::rename(old.c_str(), bundle.c_str());
    fs::remove_all(tmp, ec);
    tmp_guard.Release();
    swapping.reset();
    throw;
  }
  if (moved_old_aside) {
    fs::remove_all(old, ec);
    Step(8);
  }
  if (exchanged) {
    fs::remove_all(tmp, ec);
    tmp_guard.Release();
    Step(8);
  }
  swapping.reset();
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
  return ReadManifestIn(OpenedBundle(bundle_dir));
}

HybridMap LoadBundle(const std::string& bundle_dir) {
  const OpenedBundle opened(bundle_dir);
  const fs::path& dir = opened.dir();
  const BundleManifest manifest = ReadManifestIn(opened);

  HybridMap map;
  {
    std::vector<uint8_t> bytes = ReadVerified(opened, manifest, kMapFileName);
    const Container c = Container::Parse(std::move(bytes), (dir / kMapFileName).string(), internal::kMapKind,
                                         internal::kMapVersion);
    internal::DecodeMapInfo(c, map);
  }
  {
    // Decoding the node table (the bulk of the bundle) runs on several
    // threads (node_codec.cpp); the checksum is verified before it starts.
    std::vector<uint8_t> bytes = ReadVerified(opened, manifest, kNodesFileName);
    const Container c = Container::Parse(std::move(bytes), (dir / kNodesFileName).string(),
                                         internal::kNodesKind, internal::kNodesVersion);
    internal::DecodeNodes(c, map);
  }
  {
    const std::vector<uint8_t> bytes = ReadVerified(opened, manifest, kGraphFileName);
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
