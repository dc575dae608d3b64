// The output policy of every evermap command: writing an output never
// destroys something else.
//
//  1. A regular file, or a path that does not exist yet, is written
//     atomically (AtomicFileWriter: temporary file + rename).
//  2. An existing non-regular target - character or block device, FIFO,
//     socket, also behind a symlink - is written in place: opened for
//     writing, never created, truncated, renamed over or removed
//     (AtomicFileWriter does this by itself, for every writer). So is
//     whatever /dev/stdout, /dev/stderr or /dev/fd/N names.
//  3. An output that is the same file as an input of the command (same
//     st_dev + st_ino after resolving symlinks, so hard links count too) is
//     refused before the command does any work, naming both options.
//  4. An output that is, or lies inside, a protected directory (a map
//     bundle, recognised by the caller's test) is refused unless the command
//     owns that directory (`map build -o`, `map update --map`).
//  5. Directories a command owns are replaced by their own writer under its
//     own rules (map_bundle.h: only a bundle or an empty folder is replaced,
//     files the bundle does not know are kept).
//
// The command line declares the files of each command once (app_context.h)
// and runs CommandFiles::Check after parsing; writers need no checks of
// their own.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace evermap {

enum class PathKind {
  kMissing,    // nothing there (or a dangling symlink)
  kRegular,    // a regular file
  kDirectory,  // a directory
  kSpecial,    // device, FIFO or socket: written in place
};

// What `path` is, following symlinks.
PathKind ClassifyPath(const std::string& path);

// True for /dev/stdout, /dev/stderr, /dev/fd/N and /proc/self/fd/N: names of
// an open descriptor, always written in place (a regular file behind one is
// truncated and rewritten, never renamed over).
bool IsStandardStreamAlias(const std::string& path);

// Device and inode of an existing path after resolving symlinks.
struct FileIdentity {
  uint64_t device = 0;
  uint64_t inode = 0;
  friend bool operator==(const FileIdentity&, const FileIdentity&) = default;
};
std::optional<FileIdentity> IdentifyPath(const std::string& path);

// Returns a description of `dir` (e.g. "the map bundle /a/m.evmap (only
// `map build` and `map update` write into a bundle)") when it must not be
// written into, std::nullopt otherwise. `dir` is absolute and resolved.
using ProtectedDirectoryTest = std::function<std::optional<std::string>(const std::string& dir)>;

// The files one command reads and writes, each with the option that named
// it ("-o", "--input", "FILE"...), for the messages.
class CommandFiles {
 public:
  // Empty paths are ignored (an optional option not given).
  void AddInput(const std::string& option, const std::string& path);
  void AddOutput(const std::string& option, const std::string& path);
  // A directory the command writes as a whole and may also read (a bundle
  // it builds or updates): outputs inside it are allowed.
  void AddOwnedDirectory(const std::string& option, const std::string& path);

  // Rules 3 and 4 above. UsageError, e.g.
  //   "-o w.txt is the same file as --input w.txt: refusing to overwrite an
  //    input of the command; choose another output"
  //   "-o m.evmap/manifest.json is inside <what is_protected returned>:
  //    refusing to write into it; choose another output"
  void Check(const ProtectedDirectoryTest& is_protected) const;

 private:
  struct Entry {
    std::string option;
    std::string path;
  };
  std::vector<Entry> inputs_, outputs_, owned_;
};

}  // namespace evermap
