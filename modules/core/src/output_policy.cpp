#include "evermap/core/output_policy.h"

#include <sys/stat.h>

#include <filesystem>
#include <system_error>

#include "evermap/core/error.h"

namespace evermap {
namespace {

namespace fs = std::filesystem;

// The absolute path with every symlink of its existing prefix resolved.
fs::path Resolved(const std::string& path) {
  std::error_code ec;
  fs::path abs = fs::absolute(path, ec);
  if (ec) return fs::path(path);
  fs::path resolved = fs::weakly_canonical(abs, ec);
  return ec ? abs.lexically_normal() : resolved;
}

}  // namespace

bool IsStandardStreamAlias(const std::string& path) {
  for (const char* prefix : {"/dev/stdout", "/dev/stderr", "/dev/fd/", "/proc/self/fd/", "/proc/thread-self/fd/"}) {
    if (path.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

PathKind ClassifyPath(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return PathKind::kMissing;
  if (S_ISREG(st.st_mode)) return PathKind::kRegular;
  if (S_ISDIR(st.st_mode)) return PathKind::kDirectory;
  return PathKind::kSpecial;
}

std::optional<FileIdentity> IdentifyPath(const std::string& path) {
  struct stat st {};
  if (path.empty() || ::stat(path.c_str(), &st) != 0) return std::nullopt;
  return FileIdentity{static_cast<uint64_t>(st.st_dev), static_cast<uint64_t>(st.st_ino)};
}

void CommandFiles::AddInput(const std::string& option, const std::string& path) {
  if (!path.empty()) inputs_.push_back({option, path});
}

void CommandFiles::AddOutput(const std::string& option, const std::string& path) {
  if (!path.empty()) outputs_.push_back({option, path});
}

void CommandFiles::AddOwnedDirectory(const std::string& option, const std::string& path) {
  if (!path.empty()) owned_.push_back({option, path});
}

void CommandFiles::Check(const ProtectedDirectoryTest& is_protected) const {
  // Rule 3: never overwrite an input. Writing into a device or FIFO that is
  // also read (e.g. /dev/stdin and /dev/stdout on one terminal) destroys
  // nothing, so only regular files and directories count.
  const auto check_not_an_input = [&](const Entry& out) {
    const PathKind kind = ClassifyPath(out.path);
    if (kind != PathKind::kRegular && kind != PathKind::kDirectory) return;
    const std::optional<FileIdentity> id = IdentifyPath(out.path);
    for (const Entry& in : inputs_) {
      if (IdentifyPath(in.path) == id) {
        throw UsageError(out.option + " " + out.path + " is the same file as " + in.option + " " + in.path +
                         ": refusing to overwrite an input of the command; choose another output");
      }
    }
  };
  for (const Entry& out : outputs_) check_not_an_input(out);
  for (const Entry& out : owned_) check_not_an_input(out);

  // Rule 4: nothing inside a protected directory the command does not own.
  std::vector<fs::path> owned;
  for (const Entry& o : owned_) owned.push_back(Resolved(o.path));
  for (const Entry& out : outputs_) {
    const fs::path target = Resolved(out.path);
    for (fs::path dir = target;; dir = dir.parent_path()) {
      bool is_owned = false;
      for (const fs::path& o : owned) is_owned = is_owned || o == dir;
      if (is_owned) break;
      std::error_code ec;
      if (fs::is_directory(dir, ec)) {
        if (const std::optional<std::string> what = is_protected(dir.string())) {
          throw UsageError(out.option + " " + out.path + (dir == target ? " is " : " is inside ") + *what +
                           ": refusing to write into it; choose another output");
        }
      }
      if (!dir.has_relative_path()) break;  // reached the root
    }
  }
}

}  // namespace evermap
