#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "error_messages.h"

namespace evermap {
namespace {

namespace fs = std::filesystem;

class ScopedTempDir {
 public:
  ScopedTempDir() {
    std::string tmpl = (fs::temp_directory_path() / "evermap_atomic_XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~ScopedTempDir() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  ScopedTempDir(const ScopedTempDir&) = delete;
  ScopedTempDir& operator=(const ScopedTempDir&) = delete;
  const fs::path& path() const { return path_; }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

  // Names of all entries in the directory, sorted.
  std::vector<std::string> Entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  fs::path path_;
};

std::string ReadText(const std::string& path) {
  const auto bytes = ReadFileBytes(path, 1 << 30);
  return std::string(bytes.begin(), bytes.end());
}

using evermap::testing::IoErrorMessage;

bool RunningAsRoot() { return ::geteuid() == 0; }

TEST(AtomicFile, WritesAndReadsBack) {
  ScopedTempDir dir;
  const std::string path = dir.File("out.bin");
  const std::vector<uint8_t> bytes = {0, 1, 2, 255, 0};
  WriteFileAtomically(path, bytes);
  EXPECT_EQ(ReadFileBytes(path, 100), bytes);
  WriteFileAtomically(dir.File("text.txt"), std::string_view("hello\n"));
  EXPECT_EQ(ReadText(dir.File("text.txt")), "hello\n");
  WriteFileAtomically(dir.File("empty"), std::string_view());
  EXPECT_TRUE(ReadFileBytes(dir.File("empty"), 0).empty());
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"empty", "out.bin", "text.txt"}));
}

TEST(AtomicFile, StreamsManyWritesOfMixedSizes) {
  ScopedTempDir dir;
  const std::string path = dir.File("stream.bin");
  std::string expected;
  AtomicFileWriter w(path);
  EXPECT_EQ(w.path(), path);
  EXPECT_EQ(w.temp_path().rfind(path + ".tmp.", 0), 0u);
  for (int i = 0; i < 2000; ++i) {
    // Small writes get buffered, the occasional large one goes direct.
    const std::string piece(i % 500 == 0 ? 300'000 : static_cast<size_t>(i % 17),
                            static_cast<char>('a' + i % 26));
    w.Write(piece);
    expected += piece;
  }
  EXPECT_EQ(w.bytes_written(), expected.size());
  EXPECT_FALSE(fs::exists(path)) << "nothing is visible before Commit()";
  w.Commit();
  EXPECT_TRUE(w.committed());
  EXPECT_EQ(ReadText(path), expected);
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"stream.bin"}));
  EXPECT_THROW(w.Commit(), UsageError);
  EXPECT_THROW(w.Write(std::string_view("x")), UsageError);
}

TEST(AtomicFile, OverwriteReplacesWholeContent) {
  ScopedTempDir dir;
  const std::string path = dir.File("data");
  WriteFileAtomically(path, std::string(10000, 'o'));
  {
    AtomicFileWriter w(path);
    w.Write(std::string_view("new"));
    // Until Commit() readers still see the complete old file.
    EXPECT_EQ(ReadText(path), std::string(10000, 'o'));
    w.Commit();
  }
  EXPECT_EQ(ReadText(path), "new");  // not "new" + leftover old bytes
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"data"}));
}

TEST(AtomicFile, UncommittedWriterLeavesOldFileAndNoTempFiles) {
  ScopedTempDir dir;
  const std::string path = dir.File("keep.txt");
  WriteFileAtomically(path, std::string_view("old content"));
  try {
    AtomicFileWriter w(path);
    w.Write(std::string_view("half-written new con"));
    EXPECT_EQ(dir.Entries().size(), 2u);  // target + temp file
    throw std::runtime_error("failure mid-write");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(ReadText(path), "old content");
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"keep.txt"}));

  // Without an old file: nothing at all is left.
  { AtomicFileWriter w(dir.File("never.txt")); }
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"keep.txt"}));
}

TEST(AtomicFile, MovedWriterOwnsTheTempFile) {
  ScopedTempDir dir;
  AtomicFileWriter a(dir.File("moved"));
  a.Write(std::string_view("abc"));
  AtomicFileWriter b(std::move(a));
  // NOLINTNEXTLINE(bugprone-use-after-move,clang-analyzer-cplusplus.Move): on purpose.
  EXPECT_THROW(a.Commit(), UsageError);
  b.Write(std::string_view("def"));
  AtomicFileWriter c(dir.File("other"));
  c = std::move(b);  // discards c's own temp file
  c.Commit();
  EXPECT_EQ(ReadText(dir.File("moved")), "abcdef");
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"moved"}));
}

TEST(AtomicFile, PermissionsAreThoseOfANormalFile) {
  ScopedTempDir dir;
  const mode_t old_mask = ::umask(022);
  WriteFileAtomically(dir.File("new"), std::string_view("x"));
  struct stat st {};
  ASSERT_EQ(::stat(dir.File("new").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  // Replacing a file keeps its permission bits.
  ASSERT_EQ(::chmod(dir.File("new").c_str(), 0600), 0);
  WriteFileAtomically(dir.File("new"), std::string_view("y"));
  ASSERT_EQ(::stat(dir.File("new").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  ::umask(old_mask);
}

TEST(AtomicFile, MissingDirectoryGivesIoErrorNamingThePath) {
  ScopedTempDir dir;
  const std::string missing = dir.File("no/such/dir/out.bin");
  const std::string msg =
      IoErrorMessage([&] { WriteFileAtomically(missing, std::string_view("x")); });
  EXPECT_NE(msg.find(missing), std::string::npos) << msg;
  EXPECT_NE(msg.find("No such file or directory"), std::string::npos) << msg;

  // A "directory" that is a regular file.
  WriteFileAtomically(dir.File("plain"), std::string_view("x"));
  const std::string under_file = dir.File("plain/out.bin");
  const std::string msg2 = IoErrorMessage([&] { AtomicFileWriter w(under_file); });
  EXPECT_NE(msg2.find(under_file), std::string::npos) << msg2;
  EXPECT_NE(msg2.find("Not a directory"), std::string::npos) << msg2;
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"plain"}));
}

TEST(AtomicFile, UnwritableDirectoryGivesIoErrorNamingThePath) {
  ScopedTempDir dir;
  std::string target;
  if (!RunningAsRoot()) {
    const fs::path locked = dir.path() / "locked";
    fs::create_directory(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
    target = (locked / "out.bin").string();
  } else if (::access("/sys", F_OK) == 0) {
    target = "/sys/evermap_atomic_file_test.bin";  // sysfs refuses even root
  } else {
    GTEST_SKIP() << "running as root and no /sys: no unwritable directory to test with";
  }
  const std::string msg = IoErrorMessage([&] {
    AtomicFileWriter w(target);
    w.Write(std::string_view("x"));
    w.Commit();
  });
  EXPECT_NE(msg.find(target), std::string::npos) << msg;
  EXPECT_NE(msg.find("Permission denied"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(target));
}

TEST(AtomicFile, FailedRenameKeepsTheTargetAndRemovesTheTempFile) {
  ScopedTempDir dir;
  // A non-empty directory cannot be replaced by a file.
  fs::create_directories(dir.path() / "target" / "inside");
  const std::string target = dir.File("target");
  const std::string msg = IoErrorMessage([&] {
    AtomicFileWriter w(target);
    w.Write(std::string_view("data"));
    w.Commit();
  });
  EXPECT_NE(msg.find("cannot rename"), std::string::npos) << msg;
  EXPECT_NE(msg.find(target), std::string::npos) << msg;
  EXPECT_TRUE(fs::is_directory(dir.path() / "target" / "inside"));
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"target"}));
}

TEST(AtomicFile, ReadFileBytesEnforcesTheLimit) {
  ScopedTempDir dir;
  const std::string path = dir.File("limit.bin");
  WriteFileAtomically(path, std::string(1000, 'z'));
  EXPECT_EQ(ReadFileBytes(path, 1000).size(), 1000u);
  try {
    ReadFileBytes(path, 999);
    ADD_FAILURE() << "limit not enforced";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()), path + " is 1000 bytes, larger than the limit of 999 bytes");
  }
  // Non-regular files are bounded while reading.
  EXPECT_THROW(ReadFileBytes("/dev/zero", 4096), DataError);
  const std::string msg = IoErrorMessage([&] { ReadFileBytes(dir.File("absent"), 10); });
  EXPECT_EQ(msg, dir.File("absent") + ": no such file, expected a file");
  EXPECT_EQ(IoErrorMessage([&] { ReadFileBytes(dir.path().string(), 10, "a model file"); }),
            dir.path().string() + ": is a directory, expected a model file");
}

}  // namespace
}  // namespace evermap
