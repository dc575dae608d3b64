#include "test_files.h"

#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

namespace evermap::testing {

std::filesystem::path SourceDir() { return EVERMAP_SOURCE_DIR; }
std::filesystem::path BinaryDir() { return EVERMAP_BINARY_DIR; }

bool ShortTestScale() {
  static const bool is_short = [] {
    const char* scale = std::getenv("EVERMAP_TEST_SCALE");
    if (scale == nullptr || std::string(scale).empty() || std::string(scale) == "full") return false;
    if (std::string(scale) == "short") return true;
    throw std::invalid_argument("EVERMAP_TEST_SCALE=" + std::string(scale) +
                                ": expected \"short\" or \"full\"");
  }();
  return is_short;
}

TempDir::TempDir() {
  const auto base = std::filesystem::temp_directory_path();
  std::string pattern = (base / "evermap-test-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::vector<uint8_t> ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

void WriteBytes(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void WriteGzip(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  gzFile f = gzopen(path.c_str(), "wb6");
  if (f == nullptr) throw std::runtime_error("cannot write " + path.string());
  const bool ok = bytes.empty() ||
                  gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size())) ==
                      static_cast<int>(bytes.size());
  if (gzclose(f) != Z_OK || !ok) throw std::runtime_error("cannot compress " + path.string());
}

std::vector<uint8_t> ReadUncompressed(const std::filesystem::path& path) {
  gzFile f = gzopen(path.c_str(), "rb");  // reads plain files transparently
  if (f == nullptr) throw std::runtime_error("cannot open " + path.string());
  std::vector<uint8_t> out;
  uint8_t buf[1 << 16];
  int n;
  while ((n = gzread(f, buf, sizeof(buf))) > 0) out.insert(out.end(), buf, buf + n);
  gzclose(f);
  if (n < 0) throw std::runtime_error("cannot decompress " + path.string());
  return out;
}

std::string ShellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

CommandResult RunCommand(const std::string& command_line) {
  TempDir dir;
  const auto out = dir / "stdout";
  const auto err = dir / "stderr";
  const std::string full = command_line + " >" + ShellQuote(out.string()) + " 2>" +
                           ShellQuote(err.string()) + " </dev/null";
  const int status = std::system(full.c_str());
  CommandResult result;
  if (status != -1 && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  auto text = [](const std::filesystem::path& p) {
    if (!std::filesystem::exists(p)) return std::string();
    const auto bytes = ReadBytes(p);
    return std::string(bytes.begin(), bytes.end());
  };
  result.out = text(out);
  result.err = text(err);
  return result;
}

}  // namespace evermap::testing
