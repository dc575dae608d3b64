// A one-line progress display for long work.
//
// It redraws "label: 45% (1234/5000) 12.3 s, ~15 s left" in place at most ten
// times a second when enabled, and prints nothing otherwise. The command line
// enables it only when stderr is a terminal and --quiet is not given, so logs
// and CI output stay clean.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>

namespace evermap {

// True when stderr is attached to a terminal.
bool StderrIsTerminal();

// The text of one progress line (no carriage return). `total` == 0 means the
// amount of work is unknown: then only the count and elapsed time appear.
std::string FormatProgressLine(const std::string& label, uint64_t done, uint64_t total,
                               double elapsed_s, const std::string& unit = "");

class ProgressLine {
 public:
  ProgressLine(std::string label, uint64_t total, bool enabled, std::string unit = "",
               std::FILE* out = stderr);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool enabled() const { return enabled_; }
  void set_total(uint64_t total) { total_ = total; }
  // Changes the label (e.g. to name the step in progress); shown at the next draw.
  void set_label(std::string label) { label_ = std::move(label); }
  // Records progress; redraws when enabled and 100 ms have passed.
  void Update(uint64_t done);
  // Clears the line (idempotent; the destructor calls it).
  void Finish();

 private:
  void Draw();

  std::string label_;
  std::string unit_;
  uint64_t total_;
  uint64_t done_ = 0;
  bool enabled_;
  bool drawn_ = false;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace evermap
