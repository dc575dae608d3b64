// Live hardware as an observation source (observation_source.h): the
// sensors of a rawlog-grabber INI (live_config.h), run through MRPT's
// hardware drivers, merged in time order into the pipeline and, at the same
// time, recorded to a rawlog named as rawlog-grabber names it.
//
// How a run goes (Run() / Produce()):
//  1. At construction every driver is created and configured
//     (CGenericSensor::createSensor + loadConfig; the checks of
//     live_driver.h: unknown class or key is a ConfigError). Nothing runs.
//  2. Run() opens the recording (<prefix>_YYYY-MM-DD_HHhMMmSSs.rawlog, local
//     time of construction, as rawlog-grabber; images a driver saves
//     externally go to <same name>_Images, which is also MRPT's image path
//     base for the run, so consumers can load them) and starts one thread per
//     sensor, `time_between_launches` apart. Each thread calls
//     setPathForExternalImages, initialize, then doProcess and
//     getObservations at the sensor's process_rate.
//  3. A dispatcher thread releases the observations in time order
//     (live_merger.h, reorder_window_ms), hands each to the recorder (its own
//     writer thread, so recording never blocks a sensor) and queues it for
//     the pipeline; the caller's thread delivers them to the visitors with
//     the rules of ObservationSource (odometry policy, ground truth).
//  4. A sensor whose driver throws (including MRPT's way of saying a file is
//     over: CCameraSensor's "Reached end index.") has ended: it is reported
//     (which one, after how many observations, the driver's message) and
//     the others go on. A sensor that delivers nothing for
//     max(1 s, 5 periods) is reported as stalled (since when), and again when
//     it resumes. When every sensor has ended, the remaining observations
//     are delivered and Run() returns.
//  5. When `stop_requested` answers true (polled every ~20 ms; e.g.
//     LiveStopSignal), the sensors are stopped and closed, everything they
//     delivered is recorded, observations not yet delivered to the pipeline
//     are counted as undelivered, and Run() returns.
// Every way out (also an exception of a visitor, which is rethrown) stops
// the sensors, closes them and closes the rawlog, which is then complete
// and valid; a recording that received nothing is removed. A write failure
// of the recording is an IoError from Run().
// Run() can be called once.
#pragma once

#include <cstdint>
#include <ctime>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "evermap/core/time.h"
#include "evermap/io/live_config.h"
#include "evermap/io/observation_source.h"

namespace evermap::io {

// rawlog-grabber's names for a recording started at `now` (local time):
// <base>_YYYY-MM-DD_HHhMMmSSs.rawlog and <base>_YYYY-MM-DD_HHhMMmSSs_Images,
// where <base> is `prefix`, or `record_dir`/<file name of prefix> when
// `record_dir` is not empty.
struct LiveRecordingPaths {
  std::string rawlog;
  std::string images_dir;
};
LiveRecordingPaths RawlogGrabberPaths(const std::string& prefix, const std::string& record_dir,
                                      std::time_t now);

struct LiveSensorStatus {
  std::string section;
  std::string driver;
  std::string label;
  double process_rate_hz = 0;
  enum class State { kWaiting, kRunning, kEnded } state = State::kWaiting;
  uint64_t observations = 0;   // delivered by the driver
  Ticks last_observation = 0;  // wall clock (mrpt::Clock) of the last delivery; 0 = none
  Ticks ended_at = 0;          // wall clock; 0 while running
  std::string end_reason;      // the driver's message, or "stopped"
  bool stalled = false;
};

struct LiveEvent {
  enum class Kind { kStarted, kEnded, kStalled, kResumed } kind = Kind::kStarted;
  size_t sensor = 0;
  std::string text;  // one line for a person: names the section and driver
};

struct LiveSourceOptions {
  std::string record_dir;  // see RawlogGrabberPaths; created if missing
  std::function<bool()> stop_requested;  // may be empty
  std::function<void(const LiveEvent&)> report;  // may be empty; called from any thread, one at a time
};

struct LiveRunStats {
  uint64_t delivered = 0;    // observations released to the pipeline
  uint64_t recorded = 0;     // objects written to the rawlog
  uint64_t undelivered = 0;  // released but not delivered (stopped)
  uint64_t late = 0;         // arrived after the reorder window (out of order)
  bool stopped = false;      // ended by stop_requested
};

class LiveSource final : public ObservationSource {
 public:
  // ConfigError for a bad driver configuration; IoError if the recording
  // already exists or its directory is missing.
  LiveSource(LiveConfig config, LiveSourceOptions options);
  ~LiveSource() override;
  LiveSource(const LiveSource&) = delete;
  LiveSource& operator=(const LiveSource&) = delete;

  std::string Name() const override;
  const LiveRecordingPaths& recording() const;
  const LiveConfig& config() const;

  // Monotonic time (ns, std::chrono::steady_clock) at which the observation
  // being delivered reached its sensor thread. Valid during a visitor call.
  int64_t current_arrival_ns() const;

  std::vector<LiveSensorStatus> Sensors() const;  // any thread
  LiveRunStats stats() const;                      // after Run()

 protected:
  void Produce(Emitter& out) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The drivers MRPT has registered (for help texts and errors), sorted.
std::vector<std::string> RegisteredLiveDrivers();

}  // namespace evermap::io
