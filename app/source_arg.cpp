#include "source_arg.h"

#include <atomic>
#include <csignal>
#include <iostream>
#include <streambuf>
#include <thread>
#include <utility>

#include "evermap/core/error.h"
#include "evermap/io/live_config.h"
#include "evermap/io/live_source.h"
#include "evermap/io/live_stop_signal.h"

namespace evermap::app {
namespace {

void AddOdometryOption(CLI::App& cmd, std::string& odometry) {
  cmd.add_option("--odometry", odometry,
                 "Odometry from CObservationOdometry (observations), CActionRobotMovement2D "
                 "increments (actions), or whichever the rawlog carries first (auto)")
      ->check(CLI::IsMember({"auto", "observations", "actions"}))
      ->capture_default_str();
}

io::OdometryPolicy Policy(const std::string& name) {
  const auto policy = io::ParseOdometryPolicy(name);
  if (!policy) throw UsageError("--odometry " + name + ": expected auto, observations or actions");
  return *policy;
}

const char* SignalName(int signo) { return signo == SIGTERM ? "SIGTERM" : "SIGINT"; }

}  // namespace

// MRPT's drivers print their progress with std::cout ("[CCameraSensor::
// initialize] ..."), from their threads, which would mix with the command's
// output (--json). While installed, std::cout writes of the thread that
// installed it go to stdout once to_stdout() is set; all others go to
// stderr. No buffer of its own: each write goes straight to the
// standard streams' (stdio-synchronised) buffers, as before.
class DriverOutputToStderr final : public std::streambuf {
 public:
  DriverOutputToStderr()
      : owner_(std::this_thread::get_id()), stdout_(std::cout.rdbuf()), stderr_(std::cerr.rdbuf()) {
    std::cout.rdbuf(this);
  }
  ~DriverOutputToStderr() override { std::cout.rdbuf(stdout_); }
  DriverOutputToStderr(const DriverOutputToStderr&) = delete;
  DriverOutputToStderr& operator=(const DriverOutputToStderr&) = delete;

  // From now on the installing thread's writes go to stdout.
  void to_stdout() { owner_to_stdout_ = true; }

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    return Target()->sputc(traits_type::to_char_type(c));
  }
  std::streamsize xsputn(const char* text, std::streamsize n) override { return Target()->sputn(text, n); }
  int sync() override { return Target()->pubsync(); }

 private:
  std::streambuf* Target() const {
    return owner_to_stdout_.load() && std::this_thread::get_id() == owner_ ? stdout_ : stderr_;
  }

  const std::thread::id owner_;
  std::streambuf* const stdout_;
  std::streambuf* const stderr_;
  std::atomic<bool> owner_to_stdout_{false};
};

void AddSourceInput(CLI::App& cmd, SourceInput& input, const std::string& what, AppContext& ctx) {
  auto* rawlog = cmd.add_option("--rawlog", input.rawlog, what)->type_name("FILE");
  auto* live = cmd.add_option("--live", input.live,
                              "Instead of --rawlog: the sensors of a rawlog-grabber INI, run live through "
                              "MRPT's drivers and recorded; SIGINT/SIGTERM end the input")
                   ->type_name("INI");
  rawlog->excludes(live);
  auto* record = cmd.add_option("--record", input.record,
                                "With --live: directory of the recording (default: where [global] "
                                "rawlog_prefix says)")
                     ->type_name("DIR")
                     ->needs(live);
  AddOdometryOption(cmd, input.odometry);
  ctx.Reads(rawlog);
  ctx.Reads(live);
  ctx.Writes(record);
  // After --help and the excludes/needs checks, before the command runs.
  cmd.parse_complete_callback([&input] {
    if (input.rawlog.empty() && input.live.empty()) throw CLI::RequiredError("--rawlog FILE or --live INI");
  });
}

InputSource::InputSource(InputSource&&) noexcept = default;
InputSource::~InputSource() = default;

void InputSource::EndOfInput(AppContext& ctx) {
  if (live_ == nullptr || !stop_) return;
  const int signo = io::LiveStopSignal::received();
  stop_.reset();  // core's handlers again: a signal from now on ends the command
  driver_output_.reset();  // the sensor threads have ended
  const io::LiveRunStats run = live_->stats();
  std::string text = live_->Name() + ": " + std::to_string(run.delivered) + " observations received, " +
                     std::to_string(run.recorded) + " recorded" +
                     (run.recorded > 0 ? " to " + rawlog_path_ : std::string(" (no recording kept)"));
  if (run.late > 0) text += "; " + std::to_string(run.late) + " arrived after the reorder window, out of order";
  if (run.stopped) {
    text = std::string("stopped by ") + SignalName(signo) + "; " + text;
    if (run.undelivered > 0) text += "; " + std::to_string(run.undelivered) + " recorded but not used";
    ctx.logger.Warn(text + "; finishing with what was received (another signal ends the command at once)");
  } else {
    ctx.logger.Info(text);
  }
}

InputSource OpenSource(const SourceInput& input, AppContext& ctx) {
  const io::OdometryPolicy policy = Policy(input.odometry);
  InputSource opened;
  if (!input.is_live()) {
    if (input.rawlog.empty()) throw UsageError("give the input: --rawlog FILE or --live INI");
    auto source = std::make_unique<io::RawlogSource>(input.rawlog);
    source->set_odometry_policy(policy);
    opened.rawlog_path_ = input.rawlog;
    opened.source_ = std::move(source);
    return opened;
  }
  io::LiveConfig config = io::LiveConfig::Load(input.live);
  opened.driver_output_ = std::make_unique<DriverOutputToStderr>();  // also what loadConfig prints
  opened.stop_ = std::make_unique<io::LiveStopSignal>();
  io::LiveSourceOptions options;
  options.record_dir = input.record;
  options.stop_requested = [] { return io::LiveStopSignal::received() != 0; };
  options.report = [&ctx](const io::LiveEvent& e) {
    if (e.kind == io::LiveEvent::Kind::kEnded || e.kind == io::LiveEvent::Kind::kStalled) {
      ctx.logger.Warn(e.text);
    } else {
      ctx.logger.Info(e.text);
    }
  };
  auto source = std::make_unique<io::LiveSource>(std::move(config), std::move(options));
  source->set_odometry_policy(policy);
  opened.live_ = source.get();
  opened.driver_output_->to_stdout();
  opened.rawlog_path_ = source->recording().rawlog;
  ctx.logger.Info(source->Name() + ": recording to " + opened.rawlog_path_);
  opened.source_ = std::move(source);
  return opened;
}

// ---- rawlog only ---------------------------------------------------------
void AddRawlogInput(CLI::App& cmd, RawlogInput& input, const std::string& what) {
  cmd.add_option("--rawlog", input.path, what)->required()->type_name("FILE");
  AddOdometryOption(cmd, input.odometry);
}

io::RawlogSource OpenRawlog(const RawlogInput& input) {
  io::RawlogSource source(input.path);
  source.set_odometry_policy(Policy(input.odometry));
  return source;
}

}  // namespace evermap::app
