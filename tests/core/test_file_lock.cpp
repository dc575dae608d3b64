// FileLock (file_lock.h): one holder at a time, the holder named, --wait
// blocking until release, release by the kernel when the holder dies. Forked
// children synchronise through pipes; nothing depends on timing.
#include "evermap/core/file_lock.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "test_files.h"

namespace evermap {
namespace {

namespace fs = std::filesystem;

std::string LockedMessage(const std::string& path, const std::string& what) {
  try {
    FileLock second(path, what);
  } catch (const LockedError& e) {
    return e.what();
  }
  return "";
}

void WriteByte(int fd) {
  const char c = 'x';
  ASSERT_EQ(::write(fd, &c, 1), 1);
}

bool ReadByte(int fd) {
  char c = 0;
  return ::read(fd, &c, 1) == 1;
}

TEST(FileLock, SecondWriterFailsNamingTheHolder) {
  testing::TempDir dir;
  const std::string path = (dir / "m.evmap.lock").string();
  const FileLock first(path, "m.evmap");
  const std::string message = LockedMessage(path, "m.evmap");
  EXPECT_NE(message.find("m.evmap is locked by PID " + std::to_string(::getpid()) + " since 20"), std::string::npos)
      << message;
  EXPECT_NE(message.find("lock file " + path), std::string::npos) << message;
  EXPECT_NE(message.find("--wait"), std::string::npos) << message;
  EXPECT_EQ(LockHolder(path).rfind("PID " + std::to_string(::getpid()) + " since ", 0), 0u);
}

TEST(FileLock, ReleasedWhenTheHolderGoesAway) {
  testing::TempDir dir;
  const std::string path = (dir / "a.lock").string();
  { const FileLock first(path, "a"); }
  const FileLock again(path, "a");
  EXPECT_TRUE(fs::exists(path)) << "the lock file stays";
}

TEST(FileLock, KernelReleasesTheLockOfAKilledHolder) {
  testing::TempDir dir;
  const std::string path = (dir / "k.lock").string();
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    const FileLock held(path, "k");
    WriteByte(ready[1]);
    ::pause();
    ::_exit(0);
  }
  ASSERT_TRUE(ReadByte(ready[0]));
  EXPECT_NE(LockedMessage(path, "k").find("locked by PID " + std::to_string(child)), std::string::npos);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(LockedMessage(path, "k"), "") << "free after the holder was killed";
  ::close(ready[0]);
  ::close(ready[1]);
}

TEST(FileLock, WaitReportsTheHolderThenBlocksUntilRelease) {
  testing::TempDir dir;
  const std::string path = (dir / "w.lock").string();
  int ready[2], release[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(release), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    {
      const FileLock held(path, "w");
      WriteByte(ready[1]);
      ReadByte(release[0]);  // hold until the parent is waiting
    }
    ::_exit(0);
  }
  ASSERT_TRUE(ReadByte(ready[0]));
  std::string reported;
  FileLockOptions options;
  options.wait = true;
  options.on_wait = [&](const std::string& holder) {
    reported = holder;
    WriteByte(release[1]);  // only now may the child let go
  };
  const FileLock mine(path, "w", options);
  EXPECT_EQ(reported.rfind("PID " + std::to_string(child) + " since ", 0), 0u) << reported;
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(LockHolder(path).rfind("PID " + std::to_string(::getpid()) + " ", 0), 0u);
  for (int fd : {ready[0], ready[1], release[0], release[1]}) ::close(fd);
}

TEST(FileLock, MissingDirectoryIsAnIoError) {
  testing::TempDir dir;
  EXPECT_THROW(FileLock((dir / "no" / "x.lock").string(), "x"), IoError);
}

}  // namespace
}  // namespace evermap
