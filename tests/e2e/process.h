// A running `evermap` process, for the tests that need two at once or send
// one a signal (cli.h runs one command to completion). Header only.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cli.h"

namespace evermap::testing {

class EvermapProcess {
 public:
  // Starts `evermap args...` with stdout and stderr going to the two files
  // and stdin from /dev/null. LeakSanitizer is off as in
  // EvermapWithoutLeakCheck (two map commands of the ASan build at once).
  EvermapProcess(const std::vector<std::string>& args, const std::filesystem::path& out,
                 const std::filesystem::path& err)
      : out_(out), err_(err) {
    const std::string binary = EvermapBinary();
    std::vector<std::string> argv_text = {binary};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setenv("LSAN_OPTIONS", "detect_leaks=0", 1);
      const int in_fd = ::open("/dev/null", O_RDONLY);
      const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (in_fd < 0 || out_fd < 0 || err_fd < 0) ::_exit(126);
      ::dup2(in_fd, 0);
      ::dup2(out_fd, 1);
      ::dup2(err_fd, 2);
      std::vector<char*> argv;
      for (std::string& a : argv_text) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(binary.c_str(), argv.data());
      ::_exit(127);
    }
  }
  ~EvermapProcess() {
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGKILL);
      Wait();
    }
  }
  EvermapProcess(const EvermapProcess&) = delete;
  EvermapProcess& operator=(const EvermapProcess&) = delete;

  pid_t pid() const { return pid_; }
  // True while the process has not exited (does not reap it).
  bool Running() const {
    siginfo_t info{};
    return ::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == 0;
  }
  void Signal(int signo) const { ::kill(pid_, signo); }
  // Waits for the end; the exit code, or -signal if a signal killed it.
  int Wait() {
    if (!waited_) {
      int status = 0;
      ::waitpid(pid_, &status, 0);
      waited_ = true;
      code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    }
    return code_;
  }
  std::string Out() const { return Text(out_); }
  std::string Err() const { return Text(err_); }

 private:
  static std::string Text(const std::filesystem::path& p) {
    if (!std::filesystem::exists(p)) return {};
    const std::vector<uint8_t> bytes = ReadBytes(p);
    return std::string(bytes.begin(), bytes.end());
  }

  std::filesystem::path out_, err_;
  pid_t pid_ = -1;
  bool waited_ = false;
  int code_ = -1;
};

}  // namespace evermap::testing
