#include "evermap/io/live_source.h"

#include <mrpt/hwdrivers/CGenericSensor.h>
#include <mrpt/img/CImage.h>
#include <mrpt/obs/CAction.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/system/datetime.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "evermap/core/error.h"
#include "evermap/io/live_merger.h"
#include "live_driver.h"
#include "live_recorder.h"

namespace evermap::io {
namespace {

int64_t SteadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

Ticks WallNow() { return mrpt::Clock::now().time_since_epoch().count(); }

std::string Describe(const LiveSensorStatus& s) {
  return "sensor [" + s.section + "] (" + s.driver + ", label " + s.label + ")";
}

}  // namespace

LiveRecordingPaths RawlogGrabberPaths(const std::string& prefix, const std::string& record_dir,
                                      std::time_t now) {
  std::tm parts{};
  localtime_r(&now, &parts);
  char postfix[64];
  std::snprintf(postfix, sizeof postfix, "_%04d-%02d-%02d_%02dh%02dm%02ds", parts.tm_year + 1900,
                parts.tm_mon + 1, parts.tm_mday, parts.tm_hour, parts.tm_min, parts.tm_sec);
  std::string base = prefix;
  if (!record_dir.empty()) {
    base = (std::filesystem::path(record_dir) / std::filesystem::path(prefix).filename()).string();
  }
  return {base + postfix + ".rawlog", base + postfix + "_Images"};
}

std::vector<std::string> RegisteredLiveDrivers() { return internal::RegisteredDriverClasses(); }

struct LiveSource::Impl {
  LiveConfig config;
  LiveSourceOptions options;
  LiveRecordingPaths paths;
  std::vector<internal::ConfiguredDriver> drivers;
  LiveMerger merger;

  mutable std::mutex status_mutex;
  std::vector<LiveSensorStatus> status;
  std::vector<int64_t> last_delivery_ns;  // steady clock; start time until the first
  size_t ended = 0;

  std::mutex report_mutex;
  std::atomic<bool> stop{false};
  std::mutex wait_mutex;
  std::condition_variable wait_cv;  // sensor sleeps, woken by a stop

  std::mutex queue_mutex;
  std::condition_variable queue_cv;
  std::deque<LiveItem> queue;  // released, for the pipeline
  bool queue_closed = false;

  std::vector<std::string> images_path_error;  // per sensor, from SetImagePaths
  std::unique_ptr<internal::LiveRecorder> recorder;
  std::vector<std::thread> sensor_threads;
  std::thread dispatcher;
  std::string old_image_base;
  bool ran = false;
  bool shut_down = false;
  int64_t current_arrival_ns = 0;
  LiveRunStats stats;

  Impl(LiveConfig c, LiveSourceOptions o)
      : config(std::move(c)),
        options(std::move(o)),
        merger(config.global.reorder_window_ms * 1'000'000) {}

  // Every driver's setPathForExternalImages, before any runs. MRPT 2.5.8's
  // cameras create the folder with mrpt::system::createDirectory, which is
  // false when it exists already, so a second camera would refuse a folder
  // the first one created (rawlog-grabber has this bug with two cameras).
  // The folder is still empty here, so it is removed before each call.
  void SetImagePaths() {
    images_path_error.assign(drivers.size(), "");
    for (size_t i = 0; i < drivers.size(); ++i) {
      std::error_code ec;
      std::filesystem::remove(paths.images_dir, ec);  // only if empty
      try {
        drivers[i].sensor->setPathForExternalImages(paths.images_dir);
      } catch (const std::exception& e) {
        images_path_error[i] = internal::DriverMessage(e.what());
      }
    }
  }

  void Report(LiveEvent::Kind kind, size_t sensor, const std::string& text) {
    if (!options.report) return;
    std::lock_guard<std::mutex> lock(report_mutex);
    options.report(LiveEvent{kind, sensor, text});
  }

  // Sleeps until `until_ns` (steady clock) or a stop; false on a stop.
  bool WaitUntil(int64_t until_ns) {
    std::unique_lock<std::mutex> lock(wait_mutex);
    const auto deadline = std::chrono::steady_clock::time_point(std::chrono::nanoseconds(until_ns));
    return !wait_cv.wait_until(lock, deadline, [&] { return stop.load(); });
  }

  void Collect(size_t i) {
    const auto list = drivers[i].sensor->getObservations();
    if (list.empty()) return;
    const int64_t arrival = SteadyNowNs();
    for (const auto& [t, object] : list) {
      if (!object) continue;
      merger.Push(LiveItem{t.time_since_epoch().count(), arrival, i, object});
    }
    bool resumed = false;
    LiveSensorStatus copy;
    {
      std::lock_guard<std::mutex> lock(status_mutex);
      LiveSensorStatus& s = status[i];
      s.observations += list.size();
      s.last_observation = WallNow();
      last_delivery_ns[i] = arrival;
      resumed = s.stalled;
      s.stalled = false;
      copy = s;
    }
    if (resumed) Report(LiveEvent::Kind::kResumed, i, Describe(copy) + " delivers again");
  }

  void SensorLoop(size_t i) {
    internal::ConfiguredDriver& d = drivers[i];
    std::string reason = "stopped";
    const int64_t launch =
        SteadyNowNs() + static_cast<int64_t>(i) * config.global.time_between_launches_ms * 1'000'000;
    if (WaitUntil(launch)) {
      try {
        if (!images_path_error[i].empty()) throw std::runtime_error(images_path_error[i]);
        d.sensor->initialize();
        LiveSensorStatus copy;
        {
          std::lock_guard<std::mutex> lock(status_mutex);
          status[i].state = LiveSensorStatus::State::kRunning;
          last_delivery_ns[i] = SteadyNowNs();
          copy = status[i];
        }
        char rate[32];
        std::snprintf(rate, sizeof rate, "%g", d.process_rate_hz);
        Report(LiveEvent::Kind::kStarted, i, Describe(copy) + " started at " + rate + " Hz");
        const auto period_ns = static_cast<int64_t>(1e9 / d.process_rate_hz);
        int64_t next = SteadyNowNs();
        while (!stop.load()) {
          d.sensor->doProcess();
          Collect(i);
          next += period_ns;
          next = std::max(next, SteadyNowNs());  // a slow driver does not burst to catch up
          if (!WaitUntil(next)) break;
        }
      } catch (const std::exception& e) {
        reason = internal::DriverMessage(e.what());
      } catch (...) {
        reason = "unknown exception";
      }
      try {
        Collect(i);  // what the driver queued before it stopped
      } catch (...) {
      }
    }
    d.sensor.reset();  // closes the device, in the thread that used it
    LiveSensorStatus copy;
    {
      std::lock_guard<std::mutex> lock(status_mutex);
      LiveSensorStatus& s = status[i];
      s.state = LiveSensorStatus::State::kEnded;
      s.ended_at = WallNow();
      s.end_reason = reason;
      copy = s;
      ++ended;
    }
    if (!stop.load()) {
      Report(LiveEvent::Kind::kEnded, i,
             Describe(copy) + " ended after " + std::to_string(copy.observations) + " observations: " + reason);
    }
  }

  void CheckStalls(int64_t now) {
    std::vector<std::pair<size_t, LiveSensorStatus>> stalled;
    {
      std::lock_guard<std::mutex> lock(status_mutex);
      for (size_t i = 0; i < status.size(); ++i) {
        LiveSensorStatus& s = status[i];
        if (s.state != LiveSensorStatus::State::kRunning || s.stalled) continue;
        const double limit_s = std::max(1.0, 5.0 / s.process_rate_hz);
        if (static_cast<double>(now - last_delivery_ns[i]) * 1e-9 > limit_s) {
          s.stalled = true;
          stalled.emplace_back(i, s);
        }
      }
    }
    for (const auto& [i, s] : stalled) {
      const std::string since = s.last_observation != 0 ? FormatIsoUtc(s.last_observation) : "its start";
      Report(LiveEvent::Kind::kStalled, i, Describe(s) + " has delivered nothing since " + since);
    }
  }

  void Release(std::vector<LiveItem> items) {
    if (items.empty()) return;
    for (const LiveItem& item : items) recorder->Append(item.object);
    {
      std::lock_guard<std::mutex> lock(queue_mutex);
      for (LiveItem& item : items) queue.push_back(std::move(item));
    }
    queue_cv.notify_one();
  }

  void DispatchLoop() {
    for (;;) {
      bool all_ended = false;
      {
        std::lock_guard<std::mutex> lock(status_mutex);
        all_ended = ended == status.size();
      }
      const int64_t now = SteadyNowNs();
      Release(merger.PopReady(now, all_ended || stop.load()));
      CheckStalls(now);
      if (all_ended && merger.buffered() == 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    {
      std::lock_guard<std::mutex> lock(queue_mutex);
      queue_closed = true;
    }
    queue_cv.notify_all();
  }

  // Stops and joins everything; closes the recording (IoError on a write
  // failure unless `quiet`). Idempotent.
  void Shutdown(bool quiet) {
    if (shut_down || !ran) return;
    shut_down = true;
    stop.store(true);
    {
      std::lock_guard<std::mutex> lock(wait_mutex);
    }
    wait_cv.notify_all();
    for (std::thread& t : sensor_threads) {
      if (t.joinable()) t.join();
    }
    if (dispatcher.joinable()) dispatcher.join();
    {
      std::lock_guard<std::mutex> lock(queue_mutex);
      stats.undelivered = queue.size();
      queue.clear();
    }
    stats.late = merger.late();
    mrpt::img::CImage::setImagesPathBase(old_image_base);
    // A camera creates the images folder even when it never uses it.
    std::error_code ec;
    if (std::filesystem::is_empty(paths.images_dir, ec) && !ec) std::filesystem::remove(paths.images_dir, ec);
    std::exception_ptr failure;
    try {
      recorder->Close();
    } catch (const std::exception&) {
      failure = std::current_exception();
    }
    stats.recorded = recorder->written();
    if (stats.recorded == 0) std::filesystem::remove(paths.rawlog, ec);  // no empty rawlog left behind
    if (failure && !quiet) std::rethrow_exception(failure);
  }
};

LiveSource::LiveSource(LiveConfig config, LiveSourceOptions options)
    : impl_(std::make_unique<Impl>(std::move(config), std::move(options))) {
  Impl& m = *impl_;
  m.paths = RawlogGrabberPaths(m.config.global.rawlog_prefix, m.options.record_dir, std::time(nullptr));
  if (!m.options.record_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(m.options.record_dir, ec);
    if (ec) throw IoError("--record " + m.options.record_dir + ": cannot create the directory: " + ec.message());
  }
  const std::filesystem::path parent = std::filesystem::absolute(m.paths.rawlog).parent_path();
  if (!std::filesystem::is_directory(parent)) {
    throw IoError(m.paths.rawlog + ": the directory of the recording does not exist (" + m.config.source +
                  " [global] rawlog_prefix)");
  }
  if (std::filesystem::exists(m.paths.rawlog)) {
    throw IoError(m.paths.rawlog + ": a recording with this name exists already (it is kept)");
  }
  if (std::filesystem::exists(m.paths.images_dir)) {
    throw IoError(m.paths.images_dir + ": the images folder of a recording with this name exists already (it is kept)");
  }
  m.paths.images_dir = std::filesystem::absolute(m.paths.images_dir).lexically_normal().string();
  m.drivers = internal::ConfigureDrivers(m.config);
  for (const internal::ConfiguredDriver& d : m.drivers) {
    LiveSensorStatus s;
    s.section = d.section;
    s.driver = d.driver;
    s.label = d.label;
    s.process_rate_hz = d.process_rate_hz;
    m.status.push_back(s);
  }
  m.last_delivery_ns.assign(m.drivers.size(), 0);
}

LiveSource::~LiveSource() { impl_->Shutdown(true); }

std::string LiveSource::Name() const { return "live " + impl_->config.source; }
const LiveRecordingPaths& LiveSource::recording() const { return impl_->paths; }
const LiveConfig& LiveSource::config() const { return impl_->config; }
int64_t LiveSource::current_arrival_ns() const { return impl_->current_arrival_ns; }

std::vector<LiveSensorStatus> LiveSource::Sensors() const {
  std::lock_guard<std::mutex> lock(impl_->status_mutex);
  return impl_->status;
}

LiveRunStats LiveSource::stats() const { return impl_->stats; }

void LiveSource::Produce(Emitter& out) {
  Impl& m = *impl_;
  if (m.ran) throw UsageError(Name() + ": a live source runs once");
  m.ran = true;
  m.recorder = std::make_unique<internal::LiveRecorder>(m.paths.rawlog, m.config.global.rawlog_gz_compress_level);
  m.old_image_base = mrpt::img::CImage::getImagesPathBase();
  mrpt::img::CImage::setImagesPathBase(m.paths.images_dir);
  m.SetImagePaths();
  for (size_t i = 0; i < m.drivers.size(); ++i) m.sensor_threads.emplace_back([&m, i] { m.SensorLoop(i); });
  m.dispatcher = std::thread([&m] { m.DispatchLoop(); });

  try {
    uint64_t entry = 0;
    for (;;) {
      if (m.options.stop_requested && m.options.stop_requested()) {
        m.stats.stopped = true;
        break;
      }
      std::unique_lock<std::mutex> lock(m.queue_mutex);
      m.queue_cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return !m.queue.empty() || m.queue_closed; });
      if (m.queue.empty()) {
        if (m.queue_closed) break;
        continue;
      }
      LiveItem item = std::move(m.queue.front());
      m.queue.pop_front();
      lock.unlock();
      m.current_arrival_ns = item.arrival_ns;
      ++entry;
      ++m.stats.delivered;
      if (const auto* obs = dynamic_cast<const mrpt::obs::CObservation*>(item.object.get())) {
        out.Observation(entry, *obs);
      } else if (const auto* action = dynamic_cast<const mrpt::obs::CAction*>(item.object.get())) {
        out.Action(entry, *action);
      }
    }
  } catch (...) {
    m.Shutdown(true);
    throw;
  }
  m.Shutdown(false);
}

}  // namespace evermap::io
