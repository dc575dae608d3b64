// Helpers shared by evermap's test suites: temporary directories, whole-file
// I/O, and the locations of shipped and system data.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace evermap::testing {

// Directory of the MRPT datasets installed by Debian's mrpt-common.
inline const std::filesystem::path kMrptDatasets = "/usr/share/mrpt/datasets";

// The project's source and build trees (compile definitions from CMake).
std::filesystem::path SourceDir();
std::filesystem::path BinaryDir();

// The scale of the long simulator runs (ctest label "long"): the full run
// unless the environment sets EVERMAP_TEST_SCALE=short, as the sanitizer pass
// of scripts/test.sh does. A short variant runs fewer simulated days or
// rounds and still checks its results; nothing is skipped. Any other value
// than "short" or "full" is a fatal error of the test run.
bool ShortTestScale();

// A fresh, empty directory removed again when the object goes away.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

std::vector<uint8_t> ReadBytes(const std::filesystem::path& path);
void WriteBytes(const std::filesystem::path& path, const std::vector<uint8_t>& bytes);

// Writes `bytes` gzip-compressed.
void WriteGzip(const std::filesystem::path& path, const std::vector<uint8_t>& bytes);

// Decompresses a gzip file (or returns the bytes of a plain one).
std::vector<uint8_t> ReadUncompressed(const std::filesystem::path& path);

// Result of running a shell command line.
struct CommandResult {
  int exit_code = -1;  // -1 when it did not exit normally (signal)
  std::string out;     // stdout
  std::string err;     // stderr
};

// Runs `command_line` with /bin/sh, capturing stdout and stderr.
CommandResult RunCommand(const std::string& command_line);

// Quotes `text` for /bin/sh.
std::string ShellQuote(const std::string& text);

}  // namespace evermap::testing
