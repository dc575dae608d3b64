// A small levelled logger for the command line and long-running pipelines.
//
// There is no global logger: the command line builds one from -v/--quiet and
// passes it to the components that report what they do. Algorithms that only
// compute return results (with their termination reason) instead of logging.
#pragma once

#include <cstdio>
#include <string_view>

namespace evermap {

enum class LogLevel : int { kError = 0, kWarn = 1, kInfo = 2, kDebug = 3 };

// Level for `--quiet` (errors only) and each `-v` (info, then debug).
LogLevel LogLevelFromFlags(int verbose_count, bool quiet);

class Logger {
 public:
  explicit Logger(LogLevel level = LogLevel::kWarn, std::FILE* out = stderr)
      : level_(level), out_(out) {}

  LogLevel level() const { return level_; }
  void set_level(LogLevel level) { level_ = level; }
  bool Enabled(LogLevel level) const { return level <= level_; }

  // Writes "[evermap] <level>: <message>\n" when the level is enabled.
  void Log(LogLevel level, std::string_view message) const;
  void Error(std::string_view message) const { Log(LogLevel::kError, message); }
  void Warn(std::string_view message) const { Log(LogLevel::kWarn, message); }
  void Info(std::string_view message) const { Log(LogLevel::kInfo, message); }
  void Debug(std::string_view message) const { Log(LogLevel::kDebug, message); }

 private:
  LogLevel level_;
  std::FILE* out_;
};

}  // namespace evermap
