#include "evermap/core/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace evermap {
namespace {

std::string Seconds(double s) {
  char buf[32];
  if (s < 60) {
    std::snprintf(buf, sizeof(buf), "%.1f s", s);
  } else {
    std::snprintf(buf, sizeof(buf), "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  }
  return buf;
}

}  // namespace

bool StderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

std::string FormatProgressLine(const std::string& label, uint64_t done, uint64_t total,
                               double elapsed_s, const std::string& unit) {
  std::string line = label + ": ";
  const std::string suffix = unit.empty() ? "" : " " + unit;
  if (total > 0) {
    const double fraction = std::min(1.0, static_cast<double>(done) / static_cast<double>(total));
    line += std::to_string(static_cast<int>(std::floor(fraction * 100.0))) + "% (" +
            std::to_string(done) + "/" + std::to_string(total) + suffix + ") " + Seconds(elapsed_s);
    if (done > 0 && done < total) {
      const double left = elapsed_s * (1.0 - fraction) / fraction;
      line += ", ~" + Seconds(left) + " left";
    }
  } else {
    line += std::to_string(done) + suffix + " " + Seconds(elapsed_s);
  }
  return line;
}

ProgressLine::ProgressLine(std::string label, uint64_t total, bool enabled, std::string unit,
                           std::FILE* out)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      enabled_(enabled && out != nullptr),
      out_(out),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressLine::~ProgressLine() { Finish(); }

void ProgressLine::Update(uint64_t done) {
  done_ = done;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  Draw();
}

void ProgressLine::Draw() {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string line = FormatProgressLine(label_, done_, total_, elapsed, unit_);
  // \r + line + erase-to-end-of-line keeps shorter redraws clean.
  std::fprintf(out_, "\r%s\x1b[K", line.c_str());
  std::fflush(out_);
  drawn_ = true;
}

void ProgressLine::Finish() {
  if (!enabled_ || !drawn_) return;
  std::fprintf(out_, "\r\x1b[K");
  std::fflush(out_);
  drawn_ = false;
}

}  // namespace evermap
