// The output policy (output_policy.h): special files written in place by
// AtomicFileWriter, outputs equal to inputs refused, outputs inside a
// protected directory refused unless owned.
#include "evermap/core/output_policy.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "test_files.h"

namespace evermap {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

size_t Entries(const fs::path& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

std::string UsageMessage(const CommandFiles& files, const ProtectedDirectoryTest& test) {
  try {
    files.Check(test);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

const ProtectedDirectoryTest kNothingProtected = [](const std::string&) { return std::nullopt; };

// ---- special files are written in place -------------------------------------

// Through a symlink, so that the test can fail without touching /dev itself:
// the old writer renamed a regular file over the link.
TEST(OutputPolicy, DeviceBehindASymlinkIsWrittenInPlace) {
  TempDir dir;
  const fs::path sink = dir / "sink";
  fs::create_symlink("/dev/null", sink);
  AtomicFileWriter w(sink.string());
  EXPECT_TRUE(w.in_place());
  EXPECT_TRUE(w.temp_path().empty());
  w.Write("discarded");
  w.Commit();
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(sink)));
  EXPECT_EQ(fs::read_symlink(sink), "/dev/null");
  EXPECT_EQ(Entries(dir.path()), 1u) << "no temporary file";
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(OutputPolicy, FullDeviceIsAnIoErrorAndStaysADevice) {
  TempDir dir;
  const fs::path full = dir / "full";
  fs::create_symlink("/dev/full", full);
  try {
    WriteFileAtomically(full.string(), std::string(1000, 'x'));
    FAIL() << "writing to /dev/full succeeded";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(full.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(full)));
  EXPECT_EQ(Entries(dir.path()), 1u);
}

TEST(OutputPolicy, FifoIsWrittenInPlace) {
  TempDir dir;
  const fs::path fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = Slurp(fifo); });  // open blocks until the writer opens
  WriteFileAtomically(fifo.string(), std::string("through the pipe\n"));
  reader.join();
  EXPECT_EQ(received, "through the pipe\n");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
  EXPECT_EQ(Entries(dir.path()), 1u);
}

TEST(OutputPolicy, DirectoryIsRefusedAndUntouched) {
  TempDir dir;
  fs::create_directory(dir / "d");
  std::ofstream(dir / "d" / "keep") << "keep";
  EXPECT_THROW(WriteFileAtomically((dir / "d").string(), std::string("x")), IoError);
  EXPECT_EQ(Slurp(dir / "d" / "keep"), "keep");
  EXPECT_EQ(Entries(dir.path()), 1u);
}

TEST(OutputPolicy, ClassifiesPaths) {
  TempDir dir;
  std::ofstream(dir / "f") << "x";
  EXPECT_EQ(ClassifyPath((dir / "f").string()), PathKind::kRegular);
  EXPECT_EQ(ClassifyPath(dir.path().string()), PathKind::kDirectory);
  EXPECT_EQ(ClassifyPath("/dev/null"), PathKind::kSpecial);
  EXPECT_EQ(ClassifyPath((dir / "missing").string()), PathKind::kMissing);
  fs::create_symlink(dir / "missing", dir / "dangling");
  EXPECT_EQ(ClassifyPath((dir / "dangling").string()), PathKind::kMissing);
}

// ---- outputs that are inputs ------------------------------------------------

TEST(OutputPolicy, OutputThatIsAnInputIsRefusedNamingBoth) {
  TempDir dir;
  const std::string w = (dir / "w.txt").string();
  std::ofstream(w) << "0\n1\n";
  CommandFiles files;
  files.AddInput("--input", w);
  files.AddOutput("-o", w);
  const std::string message = UsageMessage(files, kNothingProtected);
  EXPECT_NE(message.find("-o " + w + " is the same file as --input " + w), std::string::npos) << message;
  EXPECT_NE(message.find("refusing to overwrite an input"), std::string::npos) << message;
}

TEST(OutputPolicy, HardLinksSymlinksAndDotPathsAreTheSameFile) {
  TempDir dir;
  const fs::path w = dir / "w.txt";
  std::ofstream(w) << "data";
  fs::create_hard_link(w, dir / "hard.txt");
  fs::create_symlink(w, dir / "soft.txt");
  fs::create_directory(dir / "sub");
  for (const fs::path& alias : {dir / "hard.txt", dir / "soft.txt", dir / "sub" / ".." / "w.txt"}) {
    SCOPED_TRACE(alias.string());
    CommandFiles files;
    files.AddInput("--rawlog", w.string());
    files.AddOutput("--csv", alias.string());
    EXPECT_NE(UsageMessage(files, kNothingProtected).find("is the same file as --rawlog"), std::string::npos);
    CommandFiles reversed;  // the input through the alias
    reversed.AddInput("--ini", alias.string());
    reversed.AddOutput("--csv", w.string());
    EXPECT_NE(UsageMessage(reversed, kNothingProtected).find("is the same file as --ini"), std::string::npos);
  }
}

TEST(OutputPolicy, DistinctNewAndSpecialOutputsPass) {
  TempDir dir;
  std::ofstream(dir / "in.txt") << "in";
  std::ofstream(dir / "old.csv") << "old";
  CommandFiles files;
  files.AddInput("--input", (dir / "in.txt").string());
  files.AddInput("--times", "/dev/null");
  files.AddInput("--ini", "");  // not given
  files.AddOutput("-o", (dir / "new.fre").string());
  files.AddOutput("--csv", (dir / "old.csv").string());
  files.AddOutput("--png", "/dev/null");  // a device read and written destroys nothing
  EXPECT_EQ(UsageMessage(files, kNothingProtected), "");
}

TEST(OutputPolicy, OwnedDirectoryThatIsAnInputFileIsRefused) {
  TempDir dir;
  const std::string rawlog = (dir / "teach.rawlog").string();
  std::ofstream(rawlog) << "rawlog";
  CommandFiles files;
  files.AddInput("--rawlog", rawlog);
  files.AddOwnedDirectory("-o", rawlog);
  EXPECT_NE(UsageMessage(files, kNothingProtected).find("-o " + rawlog + " is the same file as --rawlog"),
            std::string::npos);
}

// ---- protected directories --------------------------------------------------

ProtectedDirectoryTest BundlesNamed(const std::string& suffix) {
  return [suffix](const std::string& dir) -> std::optional<std::string> {
    if (dir.size() < suffix.size() || dir.compare(dir.size() - suffix.size(), suffix.size(), suffix) != 0) {
      return std::nullopt;
    }
    return "the bundle " + dir;
  };
}

TEST(OutputPolicy, OutputInsideAProtectedDirectoryIsRefused) {
  TempDir dir;
  fs::create_directories(dir / "m.evmap" / "deeper");
  const std::string canonical = fs::canonical(dir / "m.evmap").string();
  for (const fs::path& target : {dir / "m.evmap" / "manifest.json", dir / "m.evmap" / "deeper" / "new.png",
                                 dir / "m.evmap" / "deeper" / ".." / "x.csv"}) {
    SCOPED_TRACE(target.string());
    CommandFiles files;
    files.AddInput("--map", (dir / "m.evmap").string());
    files.AddOutput("-o", target.string());
    const std::string message = UsageMessage(files, BundlesNamed(".evmap"));
    EXPECT_NE(message.find("-o " + target.string() + " is inside the bundle " + canonical), std::string::npos)
        << message;
    EXPECT_NE(message.find("refusing to write into it"), std::string::npos) << message;
  }
  CommandFiles itself;
  itself.AddOutput("-o", (dir / "m.evmap").string());
  EXPECT_NE(UsageMessage(itself, BundlesNamed(".evmap")).find(" is the bundle "), std::string::npos);
}

TEST(OutputPolicy, ProtectedDirectoryReachedThroughASymlinkIsRefused) {
  TempDir dir;
  fs::create_directory(dir / "m.evmap");
  fs::create_directory_symlink(dir / "m.evmap", dir / "alias");
  CommandFiles files;
  files.AddOutput("--csv", (dir / "alias" / "loc.csv").string());
  EXPECT_NE(UsageMessage(files, BundlesNamed(".evmap")).find("is inside the bundle"), std::string::npos);
}

TEST(OutputPolicy, OwnedProtectedDirectoryMayBeWritten) {
  TempDir dir;
  fs::create_directory(dir / "m.evmap");
  CommandFiles files;
  files.AddOwnedDirectory("--map", (dir / "m.evmap").string());
  files.AddOutput("--report", (dir / "m.evmap" / "report.txt").string());
  EXPECT_EQ(UsageMessage(files, BundlesNamed(".evmap")), "");
  CommandFiles outside;
  outside.AddOutput("-o", (dir / "plain.png").string());
  EXPECT_EQ(UsageMessage(outside, BundlesNamed(".evmap")), "");
}

}  // namespace
}  // namespace evermap
