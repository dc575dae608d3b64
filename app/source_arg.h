// The input of the pipeline commands, declared the same way everywhere.
//
// SourceInput: exactly one of
//   --rawlog FILE   an MRPT rawlog (io/rawlog_source.h), or
//   --live INI      the sensors of a rawlog-grabber INI, run through MRPT's
//                   drivers and recorded as rawlog-grabber records them
//                   (io/live_source.h), with
//   --record DIR    (only with --live) the directory of the recording,
// and `--odometry auto|observations|actions`, the odometry policy of
// io/observation_source.h (auto: the first kind the input carries -
// CObservationOdometry poses or CActionRobotMovement2D increments).
// Neither or both of --rawlog and --live, or --record without --live, is a
// usage error (exit 2) before the command does anything.
//
// A live input ends when every sensor has ended (a file-backed grabber
// reached its end) or at SIGINT/SIGTERM: from OpenSource() until
// InputSource::EndOfInput() the two signals only stop the sensors
// (io/live_stop_signal.h); the recording is closed and the command goes on
// with what it received, as if a rawlog ended there. After EndOfInput() a
// signal ends the command at once (core/signal_cleanup.h: exit 130/143,
// temporary files removed; map bundles are saved atomically, so the old one
// stays).
//
// RawlogInput / AddRawlogInput / OpenRawlog: the rawlog-only form, for the
// commands that need a file (`--rawlog` required).
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "app_context.h"
#include "evermap/io/rawlog_source.h"

namespace evermap::io {
class LiveSource;
class LiveStopSignal;
}  // namespace evermap::io

namespace evermap::app {

class DriverOutputToStderr;

struct SourceInput {
  std::string rawlog;  // --rawlog FILE
  std::string live;    // --live INI
  std::string record;  // --record DIR (with --live)
  std::string odometry = "auto";

  bool is_live() const { return !live.empty(); }
};

// Adds --rawlog (help `what`), --live, --record and --odometry to `cmd`,
// declares them to the output policy (inputs; --record an output) and
// checks, once `cmd` is parsed, that exactly one input was given.
void AddSourceInput(CLI::App& cmd, SourceInput& input, const std::string& what, AppContext& ctx);

// An opened input: the observation source plus, for a live one, its signal
// handling and recording.
class InputSource {
 public:
  InputSource(InputSource&&) noexcept;
  InputSource& operator=(InputSource&&) = delete;  // would reorder std::cout's restoring
  ~InputSource();

  io::ObservationSource& get() { return *source_; }
  bool live() const { return live_ != nullptr; }
  // For messages: the rawlog path, or "live <INI>".
  std::string Name() const { return source_->Name(); }
  // The rawlog holding the data: the --rawlog file, or the live recording
  // (rawlog-grabber's name; it exists once something was recorded).
  const std::string& rawlog_path() const { return rawlog_path_; }

  // Call once the source has been run (no-op for a rawlog). Live: restores
  // the signal handlers and std::cout (MRPT's drivers print to std::cout
  // from their threads; while the input is live that goes to stderr, so the
  // command's stdout, e.g. --json, stays clean) and reports how the input
  // ended (stopped by which signal, what was recorded where; a warning when
  // stopped). Also done by the destructor, without the report.
  void EndOfInput(AppContext& ctx);

 private:
  friend InputSource OpenSource(const SourceInput& input, AppContext& ctx);
  InputSource() = default;

  // MRPT's prints to stderr while live; declared first so it outlives the
  // source, whose destructor closes the drivers.
  std::unique_ptr<DriverOutputToStderr> driver_output_;
  std::unique_ptr<io::ObservationSource> source_;
  io::LiveSource* live_ = nullptr;  // source_, when live
  std::unique_ptr<io::LiveStopSignal> stop_;
  std::string rawlog_path_;
};

// Opens the input. Live: loads the INI (ConfigError naming file, section,
// key), configures every driver (nothing runs until the source is run) and
// takes over SIGINT/SIGTERM until EndOfInput(). Rawlog: nothing is read yet.
InputSource OpenSource(const SourceInput& input, AppContext& ctx);

// ---- rawlog only ---------------------------------------------------------
struct RawlogInput {
  std::string path;
  std::string odometry = "auto";
};

void AddRawlogInput(CLI::App& cmd, RawlogInput& input, const std::string& what);

// The rawlog as an observation source with the chosen odometry policy.
io::RawlogSource OpenRawlog(const RawlogInput& input);

}  // namespace evermap::app
