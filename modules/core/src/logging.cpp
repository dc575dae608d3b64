#include "evermap/core/logging.h"

namespace evermap {

LogLevel LogLevelFromFlags(int verbose_count, bool quiet) {
  if (quiet) return LogLevel::kError;
  if (verbose_count <= 0) return LogLevel::kWarn;
  return verbose_count == 1 ? LogLevel::kInfo : LogLevel::kDebug;
}

void Logger::Log(LogLevel level, std::string_view message) const {
  if (!Enabled(level) || out_ == nullptr) return;
  static constexpr const char* kNames[] = {"error", "warning", "info", "debug"};
  std::fprintf(out_, "[evermap] %s: %.*s\n", kNames[static_cast<int>(level)],
               static_cast<int>(message.size()), message.data());
  std::fflush(out_);
}

}  // namespace evermap
